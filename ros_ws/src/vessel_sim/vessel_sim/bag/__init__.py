"""rosbag2-conformant MCAP bags without ROS: schema texts, QoS and metadata YAML, the chunked
writer the recorder node drives, and a tolerant reader/decoder (`read_series`)."""
