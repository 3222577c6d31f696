<?xml version="1.0" encoding="UTF-8"?>
<!-- The graph's Fast DDS transport: camera images and maps are megabytes each, and with the default
     transports bursts of them lose fragments that are only repaired after a 3 s heartbeat. Shared
     memory with segments that hold a frame's images, UDP with large socket buffers for the rest and
     for other hosts, and a 50 ms heartbeat bring a 1.6 MB image to 8 ms even in bursts. Used by every
     node unless FASTRTPS_DEFAULT_PROFILES_FILE names another profile. -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>shm_large</transport_id>
      <type>SHM</type>
      <segment_size>33554432</segment_size>
      <maxMessageSize>16777216</maxMessageSize>
    </transport_descriptor>
    <transport_descriptor>
      <transport_id>udp_large</transport_id>
      <type>UDPv4</type>
      <sendBufferSize>16777216</sendBufferSize>
      <receiveBufferSize>16777216</receiveBufferSize>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="depth_completion_ros" is_default_profile="true">
    <rtps>
      <userTransports>
        <transport_id>shm_large</transport_id>
        <transport_id>udp_large</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
  <data_writer profile_name="depth_completion_ros_writer" is_default_profile="true">
    <times>
      <heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod>
    </times>
  </data_writer>
</profiles>
