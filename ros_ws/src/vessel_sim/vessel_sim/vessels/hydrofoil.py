"""The fully submerged hydrofoil: canard foils with flaps, height, pitch and roll control
(docs/hydrofoil.md)."""
from ..registry import Reference, Vessel

VESSEL = Vessel(
    name='hydrofoil', title='Hydrofoil',
    model='vessel_sim.models.hydrofoil:HydrofoilModel', params='hydrofoil.yaml',
    description='vessel_sim.description.parts:hydrofoil',
    reference=Reference('hydrofoil_s1_height_step_up', check=4.0, bench=10.0, control_rate=40.0),
    docs='docs/hydrofoil.md', layout='hydrofoil.json', statements='hydrofoil.yaml',
    # in waves: the wave kernels compile too
    warm={'environment': {'waves': {'type': 'regular', 'height': 0.5, 'period': 5.0}}})
