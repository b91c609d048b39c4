/* Helpers shared by the Cyclone DDS programs of tests/integration: cograsp's
 * types under their ROS 2 names, and JSON strings. Only Cyclone's API and
 * idlc's output are used. */
#ifndef COGRASP_CYCLONE_ROS2_TYPES_H
#define COGRASP_CYCLONE_ROS2_TYPES_H

#include <stdio.h>

#include "dds/dds.h"

/* Prints @p s as a JSON string (ids and statuses are ASCII; quotes, backslashes
 * and control characters are escaped). */
static inline void print_string(const char* s) {
  putchar('"');
  for (const char* c = s ? s : ""; *c; ++c) {
    if (*c == '"' || *c == '\\') {
      printf("\\%c", *c);
    } else if ((unsigned char)*c < 0x20) {
      printf("\\u%04x", (unsigned)(unsigned char)*c);
    } else {
      putchar(*c);
    }
  }
  putchar('"');
}

/* @p generated under its ROS 2 type name @p type_name, as fastddsgen -typeros2
 * registers it. Without XTypes metadata the type is matched by name, as Fast
 * DDS 2.x does. */
static inline dds_topic_descriptor_t ros2_descriptor(const dds_topic_descriptor_t* generated,
                                                     const char* type_name) {
  const dds_topic_descriptor_t desc = {
      .m_size = generated->m_size,
      .m_align = generated->m_align,
      .m_flagset = generated->m_flagset & ~(uint32_t)DDS_TOPIC_XTYPES_METADATA,
      .m_nkeys = generated->m_nkeys,
      .m_typename = type_name,
      .m_keys = generated->m_keys,
      .m_nops = generated->m_nops,
      .m_ops = generated->m_ops,
      .m_meta = generated->m_meta};
  return desc;
}

/* Reliable, transient-local, keep-all QoS in plain CDR (XCDR1): how these
 * programs read cograsp's topics (the writers keep what they published for
 * late readers). The caller deletes it with dds_delete_qos. */
static inline dds_qos_t* reliable_transient_keep_all_qos(void) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  const int16_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  return qos;
}

#endif
