"""The container ship: rudder, propeller, wind, manoeuvres and the heading autopilot
(docs/ship.md)."""
from ..registry import Reference, Vessel

VESSEL = Vessel(
    name='ship', title='Container ship',
    model='vessel_sim.models.ship:ShipModel', params='ship.yaml',
    description='vessel_sim.description.parts:ship',
    reference=Reference('ship_heading_30stbd_22kn', check=20.0, bench=60.0, initial={'u': 11.3},
                        control_rate=5.0),
    docs='docs/ship.md', layout='ship.json', statements='ship.yaml',
    warm={'initial': {'u': 5.0}})       # under way: the propeller's and the rudder's paths
