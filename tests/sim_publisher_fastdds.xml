<?xml version="1.0" encoding="UTF-8"?>
<!-- The Fast DDS profile of the test publisher (tests/sim_publisher.py): the project's
     (vessel_sim/dds/fastdds.xml: participant announcements every 0.25 s) and a writer heartbeat
     every 50 ms instead of 3 s. A reliable writer learns that a subscriber holds a sample from
     the subscriber's answer to a heartbeat, and resends a sample a subscriber missed (one that
     had not yet matched it) only then: with the default, each of the publisher's waits for
     acknowledgement took about 3 s; with this profile, about 50 ms. -->
<profiles xmlns="http://www.eprosima.com">
  <participant profile_name="sim_publisher_participant" is_default_profile="true">
    <rtps>
      <builtin>
        <discovery_config>
          <leaseAnnouncement>
            <sec>0</sec>
            <nanosec>250000000</nanosec>
          </leaseAnnouncement>
        </discovery_config>
      </builtin>
    </rtps>
  </participant>
  <data_writer profile_name="sim_publisher_writer" is_default_profile="true">
    <times>
      <heartbeatPeriod>
        <sec>0</sec>
        <nanosec>50000000</nanosec>
      </heartbeatPeriod>
    </times>
  </data_writer>
</profiles>
