"""`ros2 run vessel_control heading`: the lockstep shell around
vessel_control/controllers/heading.py."""
from vessel_sim.nodes.participant import main_for

from ..controllers.heading import Heading

main = main_for(Heading)
