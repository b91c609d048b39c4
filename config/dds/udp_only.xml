<?xml version="1.0" encoding="UTF-8" ?>
<!--
  UDPv4 only, for tests that impair the network (DESIGN section 8): builtin
  transports (UDPv4 + shared memory) off, one UDPv4 transport, data-sharing off
  on every writer and reader, intra-process delivery off. Load it with
    FASTRTPS_DEFAULT_PROFILES_FILE=config/dds/udp_only.xml <program>
  It has the same effect as `--transport udp` (cograsp::dds::Transport::kUdp),
  which programs can use instead; the XML also affects programs that never
  heard of the option (e.g. Fast DDS tools).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>cograsp_udpv4</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="cograsp_udp_only_participant" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>cograsp_udpv4</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <data_writer profile_name="cograsp_udp_only_writer" is_default_profile="true">
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
      </qos>
    </data_writer>

    <data_reader profile_name="cograsp_udp_only_reader" is_default_profile="true">
      <qos>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
      </qos>
    </data_reader>
  </profiles>

  <library_settings>
    <intraprocess_delivery>OFF</intraprocess_delivery>
  </library_settings>
</dds>
