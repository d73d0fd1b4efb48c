description: The test boat (tests/plugins) on an open-loop thrust timeline, ahead then turning to starboard (lockstep)
vessel: test_boat
duration: 20.0
mode: lockstep
seed: 1
commands:
  - {t: 0.0, topic: cmd/thrusters, fields: {thrust: [80.0, 80.0]}}
  - {t: 5.0, topic: cmd/thrusters, fields: {thrust: [90.0, 30.0]}}
  - {t: 12.0, topic: cmd/thrusters, fields: {thrust: [-40.0, 60.0]}}
