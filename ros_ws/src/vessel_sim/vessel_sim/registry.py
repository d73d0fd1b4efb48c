"""The vessels, sensors and laws a run can name: the plugins of the entry-point group
`vessel_sim.plugins`, declared in a package's setup.py (or a dist-info's entry_points.txt):

    [vessel_sim.plugins]
    vessel.otter = otter_sim.vessel:VESSEL          # a Vessel manifest (below)
    sensor.gnss = vessel_sim.sensors.gnss:Gnss      # a Sensor class, by its `type`
    law.heading = vessel_control.controllers.heading:Heading   # the Law of an executable

Every list of vessels (the scenario checker, the plant, the descriptions, the validation, the
bench, the tests) derives from `vessels()`, in the order of their names, so a vessel installed
by another package, or put on PYTHONPATH as a dist-info, is found by every process of a graph
without an edit here. A manifest names its parts by reference ('module:attribute'), loaded when
first used: listing the vessels imports none of their models. No ROS import.
"""
import configparser
import glob
import importlib
import os
import sys
from dataclasses import dataclass, field
from functools import lru_cache

from .parameters import ParameterError

GROUP = 'vessel_sim.plugins'
KINDS = ('vessel', 'sensor', 'law')


@dataclass(frozen=True)
class Reference:
    """A vessel's reference scenario: the closed loop that shows it, in the tests and the bench."""
    scenario: str           # a scenario name (scenarios/) or a path
    check: float            # [s] a short run of it (determinism, TF tree, library vs graph)
    bench: float            # [s] the run the bench and the soak time
    initial: dict = field(default_factory=dict)     # the bench's model-only state (SI)
    control_rate: float = 10.0                      # [Hz] of its controllers' commands


@dataclass(frozen=True)
class Vessel:
    """One vessel's manifest. Paths are absolute, or relative to this package's installed share
    directory (params/, layouts/) and its validation data (validation/)."""
    name: str               # what a scenario's `vessel:` says
    title: str              # its heading in the validation report
    model: str              # 'module:Class' of its VesselModel (models/base.py)
    params: str             # its parameter file, also the schema of its `model:` keys
    description: str        # 'module:function'(model params SI, {name: Sensor}) -> URDF parts
    reference: Reference
    docs: str               # its page, relative to the repository (or a URL)
    layout: str = ''        # its Foxglove layout (layouts/), '' for none
    statements: str = ''    # its validation rows (validation/), '' for none
    warm: dict = field(default_factory=dict)   # {'initial', 'environment'} of a compile run


def _group_files():
    """(distribution name, path) of the entry_points.txt files on sys.path that declare the group.
    Read directly: importlib.metadata's scan of every installed distribution costs about 0.1 s
    here, in each process; this costs 5 ms."""
    header = f'[{GROUP}]'
    for directory in sys.path:
        pattern = os.path.join(directory or '.', '*.*-info', 'entry_points.txt')
        for path in sorted(glob.glob(pattern)):
            with open(path) as f:
                if header in f.read():
                    # name-version.dist-info, name.egg-info: the name has no '-' (PEP 427)
                    info = os.path.basename(os.path.dirname(path))
                    yield info.rsplit('.', 1)[0].split('-')[0], path


@lru_cache(maxsize=None)
def plugins():
    """{(kind, name): (distribution name, 'module:attribute')}; the first on sys.path wins, as
    for imports."""
    found = {}
    for dist, path in _group_files():
        parser = configparser.ConfigParser(delimiters=('=',))
        parser.optionxform = str            # names are case-sensitive
        parser.read(path)
        for key, value in parser.items(GROUP):
            kind, _, name = key.strip().partition('.')
            if kind not in KINDS or not name:
                raise ParameterError(f'{path}: {key}', value,
                                     'an entry named vessel.NAME, sensor.TYPE or law.EXECUTABLE')
            found.setdefault((kind, name), (dist, value.strip()))
    return found


def resolve(reference, what='reference'):
    """The object a 'module:attribute' reference names."""
    module, _, attribute = str(reference).partition(':')
    try:
        obj = importlib.import_module(module)
        for part in attribute.split('.') if attribute else ():
            obj = getattr(obj, part)
    except (ImportError, AttributeError) as e:
        raise ParameterError(what, reference, f"an importable 'module:attribute' ({e})") from None
    return obj


@lru_cache(maxsize=None)
def vessels():
    """{name: Vessel} of every registered vessel, by name."""
    out = {}
    for (kind, name), (_, reference) in sorted(plugins().items()):
        if kind == 'vessel':
            manifest = resolve(reference, f'vessel.{name}')
            if not isinstance(manifest, Vessel) or manifest.name != name:
                raise ParameterError(f'vessel.{name}', reference, f'a Vessel manifest named {name}')
            out[name] = manifest
    return out


def names():
    return tuple(vessels())


def vessel(name, key='vessel'):
    """The manifest of vessel `name`; an unknown name is a ParameterError naming `key`."""
    known = vessels()
    if name not in known:
        raise ParameterError(key, name, 'one of ' + ', '.join(known))
    return known[name]


def part(name, attribute):
    """The object vessel `name`'s manifest names by `attribute` ('model', 'description')."""
    return resolve(getattr(vessel(name), attribute), f'vessel.{name}.{attribute}')


def model_class(name):
    return part(name, 'model')


def sensor_types():
    """{type: Sensor class} of the registered sensors."""
    return {name: resolve(reference, f'sensor.{name}')
            for (kind, name), (_, reference) in sorted(plugins().items()) if kind == 'sensor'}


def law_class(package, executable):
    """The Law behind `ros2 run package executable` (its entry law.EXECUTABLE of that package's
    distribution): scenarios name nodes, the container and the library loop load them (a plugin
    lookup, as ROS component containers do; no import between packages, and none of rclpy)."""
    found = plugins().get(('law', executable))
    if found is None or found[0].replace('-', '_') != package.replace('-', '_'):
        raise ParameterError('executable', f'{package}/{executable}', 'an executable of a '
                             'lockstep law (e.g. vessel_control/station_keeping)')
    return resolve(found[1], f'law.{executable}')


def path_of(reference, directory):
    """An absolute path as is; a relative one under `directory`."""
    return reference if os.path.isabs(reference) else os.path.join(directory, reference)
