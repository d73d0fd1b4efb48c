"""`ros2 run vessel_control station_keeping`: the lockstep shell around
vessel_control/controllers/station_keeping.py."""
from vessel_sim.nodes.participant import main_for

from ..controllers.station_keeping import StationKeeping

main = main_for(StationKeeping)
