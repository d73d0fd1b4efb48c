"""`ros2 run vessel_control thrust_allocator`: the lockstep shell around
vessel_control/controllers/thrust_allocator.py."""
from vessel_sim.nodes.participant import main_for

from ..controllers.thrust_allocator import ThrustAllocator

main = main_for(ThrustAllocator)
