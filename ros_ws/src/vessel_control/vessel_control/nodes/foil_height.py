"""`ros2 run vessel_control foil_height`: the lockstep shell around
vessel_control/controllers/foil_height.py."""
from vessel_sim.nodes.participant import main_for

from ..controllers.foil_height import FoilHeight

main = main_for(FoilHeight)
