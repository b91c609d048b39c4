/* A Cyclone DDS participant that knows cograsp only through its IDL (compiled
 * by Cyclone's idlc, not linked to any cograsp code).
 *
 * read_trial_result DOMAIN TIMEOUT_S
 *   reads one sample of rt/cograsp/trial_result and prints its typed fields as
 *   one JSON object on stdout. Exit: 0 a sample was printed, 1 none arrived
 *   within TIMEOUT_S, 2 bad use or a DDS error.
 * read_trial_result spy DOMAIN TRIAL_ID
 *   an unauthenticated outsider: reads every cograsp topic and, every 200 ms,
 *   publishes a bogus TrialSpec and an Observation (a1 to a2) for TRIAL_ID.
 *   Prints "ready" once its endpoints exist; on SIGTERM prints
 *   "read N matched M" (samples received, remote endpoints it ever matched)
 *   and exits 0 (2 on a DDS error). */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "AgentStatus.h"
#include "ExecutedGrasp.h"
#include "Hypotheses.h"
#include "Observation.h"
#include "TrialResult.h"
#include "TrialSpec.h"
#include "dds/dds.h"
#include "ros2_types.h"

static void print_uints(const char* name, const dds_sequence_unsigned_long* seq) {
  printf("\"%s\":[", name);
  for (uint32_t i = 0; i < seq->_length; ++i) printf("%s%u", i ? "," : "", seq->_buffer[i]);
  printf("],");
}

static volatile sig_atomic_t stop_requested = 0;
static void request_stop(int signal_number) {
  (void)signal_number;
  stop_requested = 1;
}

/* One cograsp topic of the spy: a reader and, for the topics it forges, a
 * writer with its bogus sample. */
struct tap {
  const char* topic_name;
  dds_topic_descriptor_t desc;
  const void* fake; /* NULL: read only */
  dds_entity_t reader, writer;
  dds_instance_handle_t own_writer;
};

static int fail(const char* what, dds_return_t code) {
  fprintf(stderr, "read_trial_result spy: %s: %s\n", what, dds_strretcode(code));
  return 2;
}

static int run_spy(dds_domainid_t domain, char* trial_id) {
  char a1[] = "a1", a2[] = "a2", hand[] = "barrett_bh8_280", text[] = "intruder";
  char de[] = "DE", t3[] = "T3", pose[] = "pose", primitive[] = "primitive";
  struct cograsp_msg_AgentSlot slots[2] = {{a1, hand, text, 0}, {a2, hand, text, 1}};
  cograsp_msg_TrialSpec spec;
  memset(&spec, 0, sizeof spec);
  spec.trial_id = trial_id;
  spec.object_id = spec.object_checksum = spec.object_path = text;
  spec.tasks_path = spec.tasks_checksum = text;
  spec.pose_wo.orientation[0] = 1.0;
  spec.metric = t3;
  spec.method = de;
  spec.p_success = 0.5;
  spec.agents._length = spec.agents._maximum = 2;
  spec.agents._buffer = slots;
  spec.observation.kind = pose;
  spec.seed = 1;
  spec.num_hypotheses = 1;
  spec.preplanner.kind = primitive;
  spec.preplanner.density = 1.0;
  spec.monte_carlo_samples = 1;
  spec.timeouts.discovery_s = spec.timeouts.preplan_s = spec.timeouts.turn_s = 1.0;
  cograsp_msg_Observation observation;
  memset(&observation, 0, sizeof observation);
  observation.trial_id = trial_id;
  observation.observed_agent = a1;
  observation.recipient = a2;
  observation.pose_op.position[0] = 0.5;
  observation.pose_op.orientation[0] = 1.0;

  struct tap taps[] = {
      {.topic_name = "rt/cograsp/trial_spec",
       .desc = ros2_descriptor(&cograsp_msg_TrialSpec_desc, "cograsp::msg::dds_::TrialSpec_"),
       .fake = &spec},
      {.topic_name = "rt/cograsp/agent_status",
       .desc = ros2_descriptor(&cograsp_msg_AgentStatus_desc, "cograsp::msg::dds_::AgentStatus_")},
      {.topic_name = "rt/cograsp/hypotheses",
       .desc = ros2_descriptor(&cograsp_msg_Hypotheses_desc, "cograsp::msg::dds_::Hypotheses_")},
      {.topic_name = "rt/cograsp/executed_grasp",
       .desc =
           ros2_descriptor(&cograsp_msg_ExecutedGrasp_desc, "cograsp::msg::dds_::ExecutedGrasp_")},
      {.topic_name = "rt/cograsp/observation",
       .desc = ros2_descriptor(&cograsp_msg_Observation_desc, "cograsp::msg::dds_::Observation_"),
       .fake = &observation},
      {.topic_name = "rt/cograsp/trial_result",
       .desc = ros2_descriptor(&cograsp_msg_TrialResult_desc, "cograsp::msg::dds_::TrialResult_")},
  };
  const size_t ntaps = sizeof taps / sizeof taps[0];

  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) return fail("dds_create_participant", participant);
  /* Readers match every writer (reliable, volatile, no liveliness request);
   * writers offer what every cograsp reader asks (reliable, transient local).
   * A forged topic's reader and writer match each other: that match and the
   * spy's own samples are not counted. */
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  const int16_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  dds_qos_t* writer_qos = dds_create_qos();
  dds_copy_qos(writer_qos, qos);
  dds_qset_durability(writer_qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  const dds_entity_t waitset = dds_create_waitset(participant);
  for (size_t i = 0; i < ntaps; ++i) {
    const dds_entity_t topic =
        dds_create_topic(participant, &taps[i].desc, taps[i].topic_name, NULL, NULL);
    if (topic < 0) return fail("dds_create_topic", topic);
    taps[i].reader = dds_create_reader(participant, topic, qos, NULL);
    if (taps[i].reader < 0) return fail("dds_create_reader", taps[i].reader);
    const dds_entity_t readable = dds_create_readcondition(taps[i].reader, DDS_ANY_STATE);
    dds_waitset_attach(waitset, readable, taps[i].reader);
    if (taps[i].fake) {
      taps[i].writer = dds_create_writer(participant, topic, writer_qos, NULL);
      if (taps[i].writer < 0) return fail("dds_create_writer", taps[i].writer);
      dds_get_instance_handle(taps[i].writer, &taps[i].own_writer);
    }
  }
  dds_delete_qos(writer_qos);
  dds_delete_qos(qos);
  signal(SIGTERM, request_stop);
  signal(SIGINT, request_stop);
  printf("ready\n");
  fflush(stdout);

  unsigned long read = 0;
  dds_time_t next_injection = dds_time();
  while (!stop_requested) {
    dds_waitset_wait_until(waitset, NULL, 0, next_injection);
    for (size_t i = 0; i < ntaps; ++i) {
      void* samples[16] = {NULL};
      dds_sample_info_t info[16];
      dds_return_t n;
      while ((n = dds_take(taps[i].reader, samples, info, 16, 16)) > 0) {
        for (dds_return_t k = 0; k < n; ++k) {
          const int own = taps[i].writer && info[k].publication_handle == taps[i].own_writer;
          read += info[k].valid_data && !own ? 1 : 0;
        }
        dds_return_loan(taps[i].reader, samples, n);
      }
      if (n < 0) return fail("dds_take", n);
    }
    if (dds_time() >= next_injection) {
      for (size_t i = 0; i < ntaps; ++i) {
        if (taps[i].fake) (void)dds_write(taps[i].writer, taps[i].fake);
      }
      next_injection = dds_time() + DDS_MSECS(200);
    }
  }
  unsigned long matched = 0;
  for (size_t i = 0; i < ntaps; ++i) {
    const uint32_t self = taps[i].writer ? 1 : 0;
    dds_subscription_matched_status_t subscription;
    if (dds_get_subscription_matched_status(taps[i].reader, &subscription) == DDS_RETCODE_OK) {
      matched += subscription.total_count - (subscription.total_count < self ? 0 : self);
    }
    dds_publication_matched_status_t publication;
    if (taps[i].writer &&
        dds_get_publication_matched_status(taps[i].writer, &publication) == DDS_RETCODE_OK) {
      matched += publication.total_count - (publication.total_count < self ? 0 : self);
    }
  }
  printf("read %lu matched %lu\n", read, matched);
  fflush(stdout);
  dds_delete(participant);
  return 0;
}

int main(int argc, char** argv) {
  if (argc == 4 && strcmp(argv[1], "spy") == 0) {
    return run_spy((dds_domainid_t)atoi(argv[2]), argv[3]);
  }
  if (argc != 3) {
    fprintf(stderr,
            "usage: read_trial_result DOMAIN TIMEOUT_S | read_trial_result spy DOMAIN TRIAL_ID\n");
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const double timeout_s = atof(argv[2]);
  const dds_topic_descriptor_t desc =
      ros2_descriptor(&cograsp_msg_TrialResult_desc, "cograsp::msg::dds_::TrialResult_");

  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "dds_create_participant: %s\n", dds_strretcode(participant));
    return 2;
  }
  const dds_entity_t topic =
      dds_create_topic(participant, &desc, "rt/cograsp/trial_result", NULL, NULL);
  if (topic < 0) {
    fprintf(stderr, "dds_create_topic: %s\n", dds_strretcode(topic));
    return 2;
  }
  /* The referee's QoS: reliable, transient local, keep all; plain CDR (XCDR1). */
  dds_qos_t* qos = reliable_transient_keep_all_qos();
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
      printf(
          "\"quality_ts\":%.17g,\"quality_nts\":%.17g,\"go_quality_ts\":%.17g,"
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
