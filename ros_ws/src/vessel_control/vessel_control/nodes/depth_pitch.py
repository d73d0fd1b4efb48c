"""`ros2 run vessel_control depth_pitch`: the lockstep shell around
vessel_control/controllers/depth_pitch.py."""
from vessel_sim.nodes.participant import main_for

from ..controllers.depth_pitch import DepthPitch

main = main_for(DepthPitch)
