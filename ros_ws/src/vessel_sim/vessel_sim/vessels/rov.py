"""The inspection ROV: four thrusters, station keeping in a current (docs/rov.md)."""
from ..registry import Reference, Vessel

VESSEL = Vessel(
    name='rov', title='Inspection ROV',
    model='vessel_sim.models.rov:RovModel', params='rov.yaml',
    description='vessel_sim.description.parts:rov',
    reference=Reference('rov_station_keeping', check=20.0, bench=30.0, initial={'down': 5.0},
                        control_rate=10.0),
    docs='docs/rov.md', layout='rov.json', statements='rov.yaml')
