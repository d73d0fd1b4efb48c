"""The plant's parameters without ROS (runtime/vessel.py `VesselPlant.from_params`, as the plant
node reads them): an invalid value, or a parameter file that cannot be read, is a ParameterError
whose one line names the parameter and what is allowed. The node prints that line and exits
with code 2 (test_plant_node.py)."""
import os

import pytest

from graph import ROOT
from plant_loop import plant
from vessel_sim.parameters import ParameterError


def one_line_error(**params):
    """The message of the ParameterError that the plant of `params` raises."""
    with pytest.raises(ParameterError) as err:
        plant('/rov', **params)
    text = str(err.value)
    assert '\n' not in text, text
    return text


@pytest.mark.parametrize('param, value, needle', [
    ('model.inertia_surge', -5.0, "model.inertia_surge' = -5.0"),
    ('vessel', 'boat', "'vessel' = 'boat'"),
    ('sensors.imu.rate', -1.0, 'sensors.imu.rate'),
    ('tf_child_frame', '/base', "'tf_child_frame' = '/base'"),
    ('frame_prefix', 'rov2', "'frame_prefix' = 'rov2'"),
])
def test_invalid_parameter_is_one_line_naming_it_and_the_allowed_range(param, value, needle):
    text = one_line_error(**{param: value})
    assert needle in text and 'allowed' in text, text


@pytest.mark.parametrize('text, needle', [
    ('model: {mass: [1, 2\n', "'params_file'"),                 # not YAML
    ('- 1\n- 2\n', 'expected a mapping'),                      # not a mapping
    (None, "'model.inertia_surge' = 'heavy'"),                 # a value of the wrong kind
])
def test_invalid_parameter_file_is_one_line(text, needle, tmp_path):
    path = tmp_path / 'rov.yaml'
    if text is None:
        src = os.path.join(ROOT, 'ros_ws', 'src', 'vessel_sim', 'params', 'rov.yaml')
        with open(src) as f:
            lines = f.read().splitlines()
        lines = [('  inertia_surge: heavy' if ln.startswith('  inertia_surge:') else ln)
                 for ln in lines]
        assert '  inertia_surge: heavy' in lines
        text = '\n'.join(lines) + '\n'
    path.write_text(text)
    assert needle in one_line_error(vessel='rov', params_file=str(path))
