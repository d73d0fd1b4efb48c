"""`ros2 run vessel_sim manoeuvre`: the lockstep shell around runtime/manoeuvre_driver.py."""
from ..runtime.manoeuvre_driver import ManoeuvreDriver
from .participant import main_for

main = main_for(ManoeuvreDriver)
