"""rosbag2-conformant MCAP bags without ROS: schema texts, QoS and metadata YAML, the chunked
writer the recorder node drives, a tolerant reader, and time series decoded from CDR straight
into numpy columns (`columns.Columns`, `series.read_series`)."""
