description: The test boat (tests/plugins) holds its heading, then turns 60 degrees to starboard, through its own law and the thrust allocator (lockstep)
vessel: test_boat
duration: 20.0
mode: lockstep
seed: 1
control_rate: 10.0
nodes:
  - {package: test_boat, executable: heading_hold}
  - {package: vessel_control, executable: thrust_allocator}
setpoints:
  - {t: 0.0, topic: setpoint/heading, type: vessel_msgs/msg/HeadingSetpoint, fields: {heading: 0.0}}
  - {t: 5.0, topic: setpoint/heading, type: vessel_msgs/msg/HeadingSetpoint, fields: {heading: 1.0472}}
metrics: test_boat.metrics:heading_hold
