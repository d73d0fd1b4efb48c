"""The vessel registry (vessel_sim/registry.py): what it finds, its errors, and the rule that every
list of vessels derives from it."""
import importlib.metadata
import os
import re
import subprocess
import sys

import pytest

from vessel_sim import registry
from vessel_sim.config import load_vessel_config, params_dir
from vessel_sim.models.base import ParameterError

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


@pytest.fixture
def plugin_path(tmp_path, monkeypatch):
    """A directory on sys.path for dist-infos written by a test; the registry rescans."""
    monkeypatch.syspath_prepend(str(tmp_path))
    registry.plugins.cache_clear()
    registry.vessels.cache_clear()
    yield tmp_path
    registry.plugins.cache_clear()
    registry.vessels.cache_clear()


def dist_info(where, name, entries, module=None):
    info = where / f'{name}-0.1.dist-info'
    info.mkdir()
    (info / 'METADATA').write_text(f'Metadata-Version: 2.1\nName: {name}\nVersion: 0.1\n')
    (info / 'entry_points.txt').write_text('[vessel_sim.plugins]\n' + ''.join(
        f'{k} = {v}\n' for k, v in entries.items()))
    if module:
        (where / f'{name}.py').write_text(module)


def test_the_scan_finds_what_importlib_metadata_finds():
    ours = {f'{kind}.{name}': value for (kind, name), (_, value) in registry.plugins().items()}
    theirs = {e.name: e.value for e in importlib.metadata.entry_points(group=registry.GROUP)}
    assert ours == theirs
    built_in = [n for n, m in registry.vessels().items() if m.model.startswith('vessel_sim.')]
    assert len(built_in) == 4, built_in


def test_every_manifest_names_parts_that_exist():
    for name, m in registry.vessels().items():
        model = registry.model_class(name)
        assert model.name == name
        cfg = load_vessel_config(name)
        assert cfg['model'] and cfg['sensors'], name
        assert callable(registry.part(name, 'description'))
        assert m.reference.check > 0 and m.reference.bench >= m.reference.check
        if not os.path.isabs(m.params):     # this package's: its files are in the tree
            assert os.path.isfile(registry.path_of(m.params, params_dir()))
            assert os.path.isfile(os.path.join(ROOT, m.docs)), m.docs


def test_an_unknown_vessel_names_the_key_and_the_vessels():
    with pytest.raises(ParameterError) as e:
        registry.vessel('rvo', 'vessels.0.vessel')
    assert e.value.name == 'vessels.0.vessel' and 'rov' in str(e.value) and 'ship' in str(e)


def test_a_vessel_from_a_dist_info_on_the_path_is_listed(plugin_path):
    manifest = ('from vessel_sim.registry import Reference, Vessel\n'
                "VESSEL = Vessel(name='raft', title='Raft', model='x:Y', params='/raft.yaml',\n"
                "                description='x:f', reference=Reference('raft.yaml', 1, 2),\n"
                "                docs='raft.md')\n")
    dist_info(plugin_path, 'raft_pkg', {'vessel.raft': 'raft_pkg:VESSEL'}, manifest)
    assert 'raft' in registry.names() and registry.vessel('raft').title == 'Raft'
    assert not registry.vessel('raft').statements


def test_a_misnamed_entry_or_manifest_is_an_error(plugin_path):
    dist_info(plugin_path, 'bad_pkg', {'vessels.raft': 'bad_pkg:VESSEL'})
    with pytest.raises(ParameterError, match='vessel.NAME, sensor.TYPE or law.EXECUTABLE'):
        registry.plugins()
    registry.plugins.cache_clear()
    (plugin_path / 'bad_pkg-0.1.dist-info' / 'entry_points.txt').write_text(
        '[vessel_sim.plugins]\nvessel.raft = bad_pkg:VESSEL\n')
    (plugin_path / 'bad_pkg.py').write_text('VESSEL = 3\n')
    with pytest.raises(ParameterError, match='a Vessel manifest named raft'):
        registry.vessels()


def test_a_reference_that_does_not_import_names_itself():
    with pytest.raises(ParameterError) as e:
        registry.resolve('vessel_sim.no_such_module:X', 'vessel.raft.model')
    assert e.value.name == 'vessel.raft.model'


def test_an_unknown_law_is_an_error_naming_the_executable():
    with pytest.raises(ParameterError, match='executable'):
        registry.law_class('vessel_control', 'no_such_law')
    with pytest.raises(ParameterError, match='executable'):      # another package's name
        registry.law_class('vessel_sim', 'heading')


def test_no_python_line_outside_the_registry_lists_three_vessel_names():
    """Every list of vessels derives from the registry: no tracked .py line outside the
    manifests names three of them."""
    names = registry.names()
    literal = re.compile(r"""['"](%s)['"]""" % '|'.join(map(re.escape, names)))
    files = subprocess.run(['git', 'ls-files', '*.py'], cwd=ROOT, capture_output=True, text=True,
                           check=True).stdout.split()
    own = ('ros_ws/src/vessel_sim/vessel_sim/registry.py',
           'ros_ws/src/vessel_sim/vessel_sim/vessels/')
    bad = []
    for rel in files:
        if rel.startswith(own):
            continue
        with open(os.path.join(ROOT, rel)) as f:
            for n, line in enumerate(f, 1):
                if len(set(literal.findall(line))) >= 3:
                    bad.append(f'{rel}:{n}: {line.strip()}')
    assert not bad, '\n'.join(bad)


def test_listing_the_vessels_imports_no_model():
    code = ('import sys; from vessel_sim import registry; registry.vessels(); '
            "print(sorted(m for m in sys.modules if m.startswith('vessel_sim.models.')))")
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         check=True).stdout
    assert out.strip() == "['vessel_sim.models.base']"


def test_the_readme_lists_every_file_the_test_boat_brings():
    with open(os.path.join(ROOT, 'README.md')) as f:
        text = f.read()
    section = text.split('\n## Adding a vessel\n', 1)[1].split('\n## ', 1)[0]
    listed = set(re.findall(r'^\| `([^`]+)` \|', section, re.M))
    files = subprocess.run(['git', 'ls-files', 'tests/plugins'], cwd=ROOT, capture_output=True,
                           text=True, check=True).stdout.split()
    assert listed == {os.path.relpath(f, 'tests/plugins') for f in files}
    assert 'test_boat' in registry.names()      # registered by that dist-info
