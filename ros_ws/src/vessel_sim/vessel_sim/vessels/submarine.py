"""The submarine: planes, ballast, the LQR depth/pitch autopilot, the trim (docs/submarine.md)."""
from ..registry import Reference, Vessel

VESSEL = Vessel(
    name='submarine', title='Submarine',
    model='vessel_sim.models.submarine:SubmarineModel', params='submarine.yaml',
    description='vessel_sim.description.parts:submarine',
    reference=Reference('submarine_s9_depth_keeping', check=10.0, bench=30.0, control_rate=10.0),
    docs='docs/submarine.md', layout='submarine.json', statements='submarine.yaml')
