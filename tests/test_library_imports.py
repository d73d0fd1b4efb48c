"""What the library loop loads: no rclpy (it speaks no ROS), matplotlib only when it plots, dask
only for campaigns (each costs start-up: tools/run.py, campaign/)."""
import json
import subprocess
import sys

PROBE = r'''
import json, sys, tempfile
from vessel_sim.scenario import load_scenario
from vessel_sim.tools.run import run_library, summarise
world = load_scenario('rov_station_keeping', ['duration=1', 'plots=' + sys.argv[1]])
out = tempfile.mkdtemp()
series, wall = run_library(world, out, show_progress=False)
summarise(world, series, out, wall)
print(json.dumps({m: m in sys.modules for m in ('rclpy', 'matplotlib', 'dask')}))
'''


def _loaded(plots):
    proc = subprocess.run([sys.executable, '-c', PROBE, plots], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return json.loads(proc.stdout.splitlines()[-1])


def test_no_ros_no_plotting_library_without_plots():
    assert _loaded('null') == {'rclpy': False, 'matplotlib': False, 'dask': False}


def test_matplotlib_only_to_plot():
    assert _loaded('vessel_sim.plots.rov:station_keeping') == \
        {'rclpy': False, 'matplotlib': True, 'dask': False}
