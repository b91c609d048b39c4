/* A Cyclone DDS participant that knows cograsp only through idl/TrialResult.idl
 * (compiled by Cyclone's idlc, not linked to any cograsp code): it reads one
 * sample of rt/cograsp/trial_result and prints its typed fields as one JSON
 * object on stdout.
 *
 * Usage: read_trial_result DOMAIN TIMEOUT_S
 * Exit: 0 a sample was printed, 1 none arrived within TIMEOUT_S, 2 bad use or
 * a DDS error. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "TrialResult.h"
#include "dds/dds.h"

/* Prints @p s as a JSON string (ids and statuses are ASCII; quotes, backslashes
 * and control characters are escaped). */
static void print_string(const char* s) {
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

static void print_uints(const char* name, const dds_sequence_unsigned_long* seq) {
  printf("\"%s\":[", name);
  for (uint32_t i = 0; i < seq->_length; ++i) printf("%s%u", i ? "," : "", seq->_buffer[i]);
  printf("],");
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: read_trial_result DOMAIN TIMEOUT_S\n");
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const double timeout_s = atof(argv[2]);

  /* ROS 2 type name, as fastddsgen -typeros2 registers it. Without XTypes
   * metadata the type is matched by name, as Fast DDS 2.x does. */
  const dds_topic_descriptor_t* generated = &cograsp_msg_TrialResult_desc;
  const dds_topic_descriptor_t desc = {
      .m_size = generated->m_size,
      .m_align = generated->m_align,
      .m_flagset = generated->m_flagset & ~(uint32_t)DDS_TOPIC_XTYPES_METADATA,
      .m_nkeys = generated->m_nkeys,
      .m_typename = "cograsp::msg::dds_::TrialResult_",
      .m_keys = generated->m_keys,
      .m_nops = generated->m_nops,
      .m_ops = generated->m_ops,
      .m_meta = generated->m_meta};

  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "dds_create_participant: %s\n", dds_strretcode(participant));
    return 2;
  }
  const dds_entity_t topic = dds_create_topic(participant, &desc, "rt/cograsp/trial_result",
                                              NULL, NULL);
  if (topic < 0) {
    fprintf(stderr, "dds_create_topic: %s\n", dds_strretcode(topic));
    return 2;
  }
  /* The referee's QoS: reliable, transient local, keep all; plain CDR (XCDR1). */
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  const int16_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (reader < 0) {
    fprintf(stderr, "dds_create_reader: %s\n", dds_strretcode(reader));
    return 2;
  }

  const dds_entity_t waitset = dds_create_waitset(participant);
  const dds_entity_t readable = dds_create_readcondition(reader, DDS_ANY_STATE);
  dds_waitset_attach(waitset, readable, reader);
  const dds_time_t deadline = dds_time() + (dds_duration_t)(timeout_s * 1e9);
  int code = 1;
  while (code == 1 && dds_time() < deadline) {
    dds_waitset_wait_until(waitset, NULL, 0, deadline);
    void* samples[1] = {NULL};
    dds_sample_info_t info[1];
    const dds_return_t n = dds_take(reader, samples, info, 1, 1);
    if (n < 0) {
      fprintf(stderr, "dds_take: %s\n", dds_strretcode(n));
      code = 2;
    } else if (n == 1 && info[0].valid_data) {
      const cograsp_msg_TrialResult* r = samples[0];
      printf("{\"trial_id\":");
      print_string(r->trial_id);
      printf(",\"attempt\":%u,\"status\":", r->attempt);
      print_string(r->status);
      printf(",\"reason\":");
      print_string(r->reason);
      printf(",\"agent_ids\":[");
      for (uint32_t i = 0; i < r->agent_ids._length; ++i) {
        if (i) putchar(',');
        print_string(r->agent_ids._buffer[i]);
      }
      printf("],");
      print_uints("choices", &r->choices);
      print_uints("go_choices", &r->go_choices);
      printf("\"quality_ts\":%.17g,\"quality_nts\":%.17g,\"go_quality_ts\":%.17g,"
             "\"go_quality_nts\":%.17g,\"go_is_bound\":%s,\"percent_from_go\":%.17g,"
             "\"wall_time_s\":%.17g,\"timings\":[",
             r->quality_ts, r->quality_nts, r->go_quality_ts, r->go_quality_nts,
             r->go_is_bound ? "true" : "false", r->percent_from_go, r->wall_time_s);
      for (uint32_t i = 0; i < r->timings._length; ++i) {
        const struct cograsp_msg_AgentTiming* t = &r->timings._buffer[i];
        printf("%s{\"agent_id\":", i ? "," : "");
        print_string(t->agent_id);
        printf(",\"preplan_s\":%.17g,\"postplan_s\":%.17g,\"observation_latency_s\":%.17g}",
               t->preplan_s, t->postplan_s, t->observation_latency_s);
      }
      printf("]}\n");
      fflush(stdout);
      code = 0;
    }
    if (n > 0) dds_return_loan(reader, samples, n);
  }
  dds_delete(participant);
  if (code == 1) fprintf(stderr, "no TrialResult within %g s\n", timeout_s);
  return code;
}
