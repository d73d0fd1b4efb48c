"""`ros2 run vessel_control trim`: the lockstep shell around vessel_control/controllers/trim.py."""
from vessel_sim.nodes.participant import main_for

from ..controllers.trim import Trim

main = main_for(Trim)
