description: The test boat (tests/plugins) under its thrust allocator, a forward then a turning wrench (lockstep)
vessel: test_boat
duration: 20.0
mode: lockstep
seed: 1
control_rate: 10.0
nodes:
  - {package: vessel_control, executable: thrust_allocator}
setpoints:
  - t: 0.0
    topic: cmd/wrench
    type: geometry_msgs/msg/WrenchStamped
    fields:
      header: {frame_id: base_link}
      wrench: {force: {x: 80.0}}
  - t: 5.0
    topic: cmd/wrench
    type: geometry_msgs/msg/WrenchStamped
    fields:
      header: {frame_id: base_link}
      wrench: {force: {x: 60.0}, torque: {z: 15.0}}
