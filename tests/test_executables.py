"""Every console script sits where `ros2 run` looks: install/PKG/lib/PKG/EXE, in the ament index."""
import ast
import os

import pytest

from graph import ROOT
from vessel_sim.tools.ros2run import executable_path, package_prefix


def entry_points(package):
    tree = ast.parse(open(os.path.join(ROOT, 'ros_ws', 'src', package, 'setup.py')).read())
    for node in ast.walk(tree):
        if isinstance(node, ast.Dict):
            for k, v in zip(node.keys, node.values):
                if isinstance(k, ast.Constant) and k.value == 'console_scripts':
                    return [e.value.split('=')[0].strip() for e in v.elts]
    return []


@pytest.mark.parametrize('package', ['vessel_sim', 'vessel_control'])
def test_console_scripts_installed_where_ros2_run_looks(package):
    names = entry_points(package)
    assert names, 'no console scripts found in setup.py'
    prefix = package_prefix(package)
    assert prefix == os.path.join(ROOT, 'ros_ws', 'install', package)
    for name in names:
        path = executable_path(package, name)
        assert path == os.path.join(prefix, 'lib', package, name)
        assert os.access(path, os.X_OK)


def test_unknown_executable_is_a_clear_error():
    with pytest.raises(LookupError, match="no executable 'nope'"):
        executable_path('vessel_sim', 'nope')
    with pytest.raises(LookupError, match="package 'no_such_pkg' not found"):
        package_prefix('no_such_pkg')
