<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS (2.14, ROS 2 Jazzy) profile for every process of the Ratatouille stack.

  Why: Fast DDS's default shared-memory segment is 512 KiB per participant. One Ouster
  image of 128 x 1024 mono16 is 256 KiB, so a node that publishes the reflectivity and
  range images of one scan back to back (the simulator bridge, ouster-ros itself) overwrites
  the first before a best-effort reader has taken it: the reflectivity image of nearly every
  scan was lost. An 8 MiB segment holds every image of several scans (a 2048-column image is
  512 KiB).

  Loopback only: UDP is bound to 127.0.0.1, as ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST asks.
  Point FASTRTPS_DEFAULT_PROFILES_FILE at your own profile to override this one.
-->
<dds xmlns="http://www.eprosima.com">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>shm_large_images</transport_id>
        <type>SHM</type>
        <segment_size>8388608</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="ratatouille" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>shm_large_images</transport_id>
          <transport_id>udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
