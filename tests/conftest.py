"""Test set-up shared by unit and topic-level tests.

Unit tests import the packages straight from the source tree (no build needed). Topic-level tests
start the installed executables (scripts/setup builds them) as separate processes, each test in its
own ROS_DOMAIN_ID with localhost-only discovery.
"""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
for pkg in ('vessel_sim', 'vessel_control'):
    path = os.path.join(ROOT, 'ros_ws', 'src', pkg)
    if path not in sys.path:
        sys.path.insert(0, path)
# The test boat, a vessel outside the packages (tests/plugins/test_boat): registered by its
# dist-info on the path, for this process and every process a test starts.
PLUGINS = os.path.join(ROOT, 'tests', 'plugins')
sys.path.append(PLUGINS)
os.environ['PYTHONPATH'] = os.pathsep.join(filter(None, [os.environ.get('PYTHONPATH'), PLUGINS]))

# Topic-level tests: discovery never leaves this host.
os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')

import pytest  # noqa: E402


@pytest.fixture
def ros_graph(tmp_path):
    """Processes and a probe node in a ROS domain of the test's own."""
    from graph import RosGraph
    g = RosGraph(tmp_path)
    yield g
    g.close()
