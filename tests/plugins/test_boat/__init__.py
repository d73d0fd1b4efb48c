"""A vessel that lives outside vessel_sim: a 2 m boat with two fixed thrusters, registered through
the entry-point group vessel_sim.plugins by the dist-info beside this package (put on PYTHONPATH by
tests/conftest.py, so every process of a graph finds it). What it brings is the README's list in
"Adding a vessel": this manifest, its model, parameters, description and reference scenario."""
import os

from vessel_sim.registry import Reference, Vessel

HERE = os.path.dirname(os.path.abspath(__file__))

VESSEL = Vessel(
    name='test_boat', title='Test boat (tests/plugins)',
    model='test_boat.model:TestBoatModel', params=os.path.join(HERE, 'params.yaml'),
    description='test_boat.description:parts',
    reference=Reference(os.path.join(HERE, 'reference.yaml'), check=10.0, bench=20.0,
                        control_rate=10.0),
    docs='tests/plugins/test_boat/__init__.py')
