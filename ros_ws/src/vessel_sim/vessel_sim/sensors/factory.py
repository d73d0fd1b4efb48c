"""Build a vessel's sensors from the `sensors:` section of its parameter file. No ROS imports.

    sensors:
      imu:      {type: imu, rate: 100, position: [0, 0, 0], gyro: {...}, ...}
      pressure: {type: pressure, full_scale: "300 psi", accuracy: 0.005}

Each sensor draws from generators derived from (seed, sensor name[, channel]), so adding or
reconfiguring one sensor never changes another's samples. Default topic / frame_id per type:
imu imu/data imu_link; pressure pressure pressure_link; dvl dvl dvl_link; range by kind
(altitude altitude altimeter_link, forward range sonar_link, height height height_sensor_link);
gnss gnss/fix gnss_link; anemometer weather/apparent_wind anemometer_link.
"""
from ..parameters import ParameterError, ParamReader
from ..registry import sensor_types
from ..units import convert_tree


def make_sensors(config, seed):
    """dict name -> sensor from a `sensors` mapping (unit strings allowed) and a seed >= 0."""
    ParamReader({'seed': seed}).integer('seed', None, low=0)
    config = convert_tree(config or {})
    if not isinstance(config, dict):
        raise ParameterError('sensors', config, 'a mapping of sensor names to entries')
    sensors, types = {}, sensor_types()
    for name, entry in config.items():
        if not isinstance(entry, dict):
            raise ParameterError(f'sensors.{name}', entry, 'a mapping with a type')
        kind = ParamReader(entry, f'sensors.{name}').choice('type', types, None)
        sensors[name] = types[kind](str(name), entry, seed)
    return sensors
