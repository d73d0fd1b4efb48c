# Variable-ballast pump command on `cmd/ballast`: one fixed-rate trim pump with four valve line-ups
# (submarine). The pump rate is a plant parameter; `rate_fraction` scales it (1 = rated flow).
std_msgs/Header header

uint8 PUMP_OFF = 0
uint8 AUX_TO_SEA = 1        # make lighter: pump the auxiliary tank to sea
uint8 SEA_TO_AUX = 2        # make heavier: flood the auxiliary tank from the sea
uint8 FORWARD_TO_AFT = 3    # bow lighter: forward trim tank to after trim tank
uint8 AFT_TO_FORWARD = 4    # bow heavier: after trim tank to forward trim tank

uint8 lineup
float64 rate_fraction       # [0, 1]
