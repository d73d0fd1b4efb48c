# The test boat (tests/plugins/test_boat): a made-up 2 m, 55 kg craft with round numbers, not a
# vessel of any source. It exists to show that a vessel outside vessel_sim runs everywhere the
# built-in ones do; no figure of it is validated. Its sway and yaw damping are high (a hull with
# skegs) so that its own plain PD heading law (heading_hold.py) settles: with 100 kg in sway and a
# third of this damping, the Munk moment (m_u - m_v) u v kept it swinging 40 deg about the target.
model:
  mass_surge: "70 kg"                 # 55 kg and its added mass in surge
  mass_sway: "80 kg"
  inertia_yaw: "25 kg m^2"
  damping_surge_linear: 20.0          # N/(m/s)
  damping_surge_quadratic: 10.0       # N/(m/s)^2
  damping_sway_linear: 150.0
  damping_sway_quadratic: 40.0
  damping_yaw_linear: 40.0            # N m/(rad/s)
  damping_yaw_quadratic: 5.0
  # two fixed thrusters 0.4 m either side of the centre line at the CG's height, pointing forward:
  # they push surge and yaw (vessel_sim/models/thrusters.py), the thrust a first-order lag
  thrusters:
    - {name: port, position: [-0.9, -0.4, 0.0], direction: [1.0, 0.0, 0.0],
       thrust_min: "-60 N", thrust_max: "120 N", dynamics: {time_constant: "0.2 s"}}
    - {name: starboard, position: [-0.9, 0.4, 0.0], direction: [1.0, 0.0, 0.0],
       thrust_min: "-60 N", thrust_max: "120 N", dynamics: {time_constant: "0.2 s"}}
sensors:
  imu:
    type: imu
    topic: imu/data
    rate: 50.0
    position: [0.0, 0.0, -0.1]
    gyro: {sigma: "0.05 deg/s"}
    attitude: {source: vertical_gyro, sigma: "0.2 deg"}
    heading: {accuracy: "1 deg"}
  gnss:
    type: gnss
    topic: fix
    rate: 5
    position: [0.2, 0.0, -0.5]
    origin: {latitude_deg: 63.44, longitude_deg: 10.4, altitude: 0.0}
    horizontal: {sigma: "0.5 m"}
    vertical: {sigma: "1.0 m"}
