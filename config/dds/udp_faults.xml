<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Timing for lossy links (launch_scripts/fault_trial.sh, tests/faults; see
  docs/faults.md). Use it together with `- -transport udp` (which turns off
  shared memory and data-sharing in code), or alone: it is also UDPv4-only.
    FASTRTPS_DEFAULT_PROFILES_FILE=config/dds/udp_faults.xml <program> - -transport udp
  What it changes against Fast DDS 2.9's defaults, and why:
  - writers send a heartbeat every 50 ms (default 3 s): a lost DATA or
    ACKNACK is repaired within a few 50 ms rounds instead of 3 s rounds (at
    50 % loss a round needs heartbeat, ACKNACK and DATA to pass: 1 in 8);
  - readers answer heartbeats after 5 ms, writers NACKs after 5 ms (defaults kept
    explicit);
  - participants announce themselves every 0.5 s (default 3 s) and 20 times at
    start-up every 100 ms: discovery survives a lost announcement quickly.
    The participant lease (20 s) is kept: a partition shorter than it must not
    unmatch the endpoints.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>cograsp_udpv4_faults</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="cograsp_udp_faults_participant" is_default_profile="true">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration>
              <sec>20</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>500000000</nanosec>
            </leaseAnnouncement>
            <initialAnnouncements>
              <count>20</count>
              <period>
                <sec>0</sec>
                <nanosec>100000000</nanosec>
              </period>
            </initialAnnouncements>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>cograsp_udpv4_faults</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <data_writer profile_name="cograsp_udp_faults_writer" is_default_profile="true">
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
      </qos>
      <times>
        <initialHeartbeatDelay>
          <sec>0</sec>
          <nanosec>10000000</nanosec>
        </initialHeartbeatDelay>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>50000000</nanosec>
        </heartbeatPeriod>
        <nackResponseDelay>
          <sec>0</sec>
          <nanosec>5000000</nanosec>
        </nackResponseDelay>
      </times>
    </data_writer>

    <data_reader profile_name="cograsp_udp_faults_reader" is_default_profile="true">
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
      </qos>
      <times>
        <initialAcknackDelay>
          <sec>0</sec>
          <nanosec>10000000</nanosec>
        </initialAcknackDelay>
        <heartbeatResponseDelay>
          <sec>0</sec>
          <nanosec>5000000</nanosec>
        </heartbeatResponseDelay>
      </times>
    </data_reader>
  </profiles>

  <library_settings>
    <intraprocess_delivery>OFF</intraprocess_delivery>
  </library_settings>
</dds>
