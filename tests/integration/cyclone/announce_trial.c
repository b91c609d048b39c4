/* A Cyclone DDS participant that announces a trial from TrialSpec's typed
 * fields and reads what the agents publish. It knows cograsp only through its
 * IDL (compiled by Cyclone's idlc, not linked to any cograsp code).
 *
 * announce_trial DOMAIN SPEC_FILE TIMEOUT_S
 *   SPEC_FILE has one field of TrialSpec per line, "name=value", named by its
 *   IDL path: "pose_wo.position=X Y Z", "agents[K].hand_checksum=...",
 *   "preplanner.standoffs_m=A B C"; booleans are 0 or 1; a string runs to the
 *   end of its line. Every field must be given, once. The program publishes the
 *   spec on rt/cograsp/trial_spec and prints one JSON line per AgentStatus,
 *   Hypotheses and ExecutedGrasp sample it reads. It ends once every agent of
 *   the spec has, for the spec's trial and attempt, either published its
 *   Hypotheses, its ExecutedGrasp and an AGENT_EXECUTED status, or an
 *   AGENT_FAILED status.
 *   Exit: 0 every agent executed, 3 one failed, 1 time-out, 2 bad use, a bad
 *   SPEC_FILE (one line "FILE:LINE: field: problem") or a DDS error. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "AgentStatus.h"
#include "ExecutedGrasp.h"
#include "Hypotheses.h"
#include "TrialSpec.h"
#include "dds/dds.h"
#include "ros2_types.h"

#define MAX_AGENTS 32
#define MAX_STANDOFFS 16

enum kind { STRING, U32, U64, F64, BOOL, F64_ARRAY, F64_SEQUENCE };

/* One typed field of the spec: its name in SPEC_FILE, where it goes and
 * whether the file gave it. */
struct field {
  char name[64];
  enum kind kind;
  void* target;
  size_t count; /* F64_ARRAY: its length */
  int given;
};

static const char* spec_path = "";
static int spec_line = 0;

/* One line "FILE:LINE: field: problem" (without LINE for the whole file); 2. */
static int bad(const char* field, const char* problem) {
  if (spec_line > 0) {
    fprintf(stderr, "%s:%d: %s: %s\n", spec_path, spec_line, field, problem);
  } else {
    fprintf(stderr, "%s: %s: %s\n", spec_path, field, problem);
  }
  return 2;
}

/* Parses @p text as finite doubles into @p out (at most @p max); their count. */
static int parse_doubles(const char* text, double* out, size_t max, size_t* count) {
  *count = 0;
  const char* c = text;
  for (;;) {
    while (*c == ' ') ++c;
    if (!*c) return 0;
    if (*count == max) return -1;
    char* end = NULL;
    errno = 0;
    const double v = strtod(c, &end);
    if (end == c || errno != 0 || !isfinite(v) || (*end && *end != ' ')) return -1;
    out[(*count)++] = v;
    c = end;
  }
}

static int parse_unsigned(const char* text, unsigned long long max, unsigned long long* out) {
  char* end = NULL;
  errno = 0;
  if (!*text || *text == '-' || *text == ' ') return -1;
  const unsigned long long v = strtoull(text, &end, 10);
  if (*end || errno != 0 || v > max) return -1;
  *out = v;
  return 0;
}

static int set_field(struct field* f, const char* value) {
  if (f->given) return bad(f->name, "given twice");
  f->given = 1;
  unsigned long long u = 0;
  double d[MAX_STANDOFFS];
  size_t n = 0;
  switch (f->kind) {
    case STRING: {
      char* copy = dds_string_dup(value);
      *(char**)f->target = copy;
      return 0;
    }
    case U32:
      if (parse_unsigned(value, 0xffffffffull, &u) != 0)
        return bad(f->name, "expected a 32-bit unsigned integer");
      *(uint32_t*)f->target = (uint32_t)u;
      return 0;
    case U64:
      if (parse_unsigned(value, ~0ull, &u) != 0)
        return bad(f->name, "expected a 64-bit unsigned integer");
      *(uint64_t*)f->target = (uint64_t)u;
      return 0;
    case BOOL:
      if (strcmp(value, "0") != 0 && strcmp(value, "1") != 0)
        return bad(f->name, "expected 0 or 1");
      *(bool*)f->target = value[0] == '1';
      return 0;
    case F64:
      if (parse_doubles(value, d, 1, &n) != 0 || n != 1)
        return bad(f->name, "expected one finite number");
      *(double*)f->target = d[0];
      return 0;
    case F64_ARRAY:
      if (parse_doubles(value, d, f->count, &n) != 0 || n != f->count) {
        return bad(f->name,
                   f->count == 3 ? "expected 3 finite numbers" : "expected 4 finite numbers");
      }
      memcpy(f->target, d, n * sizeof(double));
      return 0;
    case F64_SEQUENCE: {
      if (parse_doubles(value, d, MAX_STANDOFFS, &n) != 0 || n == 0) {
        return bad(f->name, "expected 1 to 16 finite numbers");
      }
      dds_sequence_double* seq = f->target;
      seq->_buffer = dds_alloc(n * sizeof(double));
      memcpy(seq->_buffer, d, n * sizeof(double));
      seq->_length = seq->_maximum = (uint32_t)n;
      seq->_release = true;
      return 0;
    }
  }
  return bad(f->name, "unknown kind");
}

static size_t add(struct field* fields, size_t n, const char* name, enum kind kind, void* target,
                  size_t count) {
  snprintf(fields[n].name, sizeof fields[n].name, "%s", name);
  fields[n].kind = kind;
  fields[n].target = target;
  fields[n].count = count;
  fields[n].given = 0;
  return n + 1;
}

/* The fields of @p s; the agents' slots are those of @p slots. */
static size_t spec_fields(cograsp_msg_TrialSpec* s, struct cograsp_msg_AgentSlot* slots,
                          struct field* f) {
  size_t n = 0;
  n = add(f, n, "trial_id", STRING, &s->trial_id, 0);
  n = add(f, n, "attempt", U32, &s->attempt, 0);
  n = add(f, n, "object_id", STRING, &s->object_id, 0);
  n = add(f, n, "object_checksum", STRING, &s->object_checksum, 0);
  n = add(f, n, "object_path", STRING, &s->object_path, 0);
  n = add(f, n, "pose_wo.position", F64_ARRAY, s->pose_wo.position, 3);
  n = add(f, n, "pose_wo.orientation", F64_ARRAY, s->pose_wo.orientation, 4);
  n = add(f, n, "placement_yaw_deg", F64, &s->placement_yaw_deg, 0);
  n = add(f, n, "placement_offset_m", F64, &s->placement_offset_m, 0);
  n = add(f, n, "metric", STRING, &s->metric, 0);
  n = add(f, n, "tasks_path", STRING, &s->tasks_path, 0);
  n = add(f, n, "tasks_checksum", STRING, &s->tasks_checksum, 0);
  n = add(f, n, "method", STRING, &s->method, 0);
  n = add(f, n, "p_success", F64, &s->p_success, 0);
  n = add(f, n, "observation.kind", STRING, &s->observation.kind, 0);
  n = add(f, n, "observation.sigma_position_m", F64, &s->observation.sigma_position_m, 0);
  n = add(f, n, "observation.sigma_rotation_deg", F64, &s->observation.sigma_rotation_deg, 0);
  n = add(f, n, "observation.sigma_contact_m", F64, &s->observation.sigma_contact_m, 0);
  n = add(f, n, "seed", U64, &s->seed, 0);
  n = add(f, n, "num_hypotheses", U32, &s->num_hypotheses, 0);
  n = add(f, n, "preplanner.kind", STRING, &s->preplanner.kind, 0);
  n = add(f, n, "preplanner.rings", U32, &s->preplanner.rings, 0);
  n = add(f, n, "preplanner.samples_per_ring", U32, &s->preplanner.samples_per_ring, 0);
  n = add(f, n, "preplanner.rolls", U32, &s->preplanner.rolls, 0);
  n = add(f, n, "preplanner.density", F64, &s->preplanner.density, 0);
  n = add(f, n, "preplanner.standoffs_m", F64_SEQUENCE, &s->preplanner.standoffs_m, 0);
  n = add(f, n, "preplanner.jitter", BOOL, &s->preplanner.jitter, 0);
  n = add(f, n, "monte_carlo_samples", U32, &s->monte_carlo_samples, 0);
  n = add(f, n, "prune", BOOL, &s->prune, 0);
  n = add(f, n, "timeouts.discovery_s", F64, &s->timeouts.discovery_s, 0);
  n = add(f, n, "timeouts.preplan_s", F64, &s->timeouts.preplan_s, 0);
  n = add(f, n, "timeouts.turn_s", F64, &s->timeouts.turn_s, 0);
  for (int k = 0; k < MAX_AGENTS; ++k) {
    char name[64];
    snprintf(name, sizeof name, "agents[%d].agent_id", k);
    n = add(f, n, name, STRING, &slots[k].agent_id, 0);
    snprintf(name, sizeof name, "agents[%d].hand_id", k);
    n = add(f, n, name, STRING, &slots[k].hand_id, 0);
    snprintf(name, sizeof name, "agents[%d].hand_checksum", k);
    n = add(f, n, name, STRING, &slots[k].hand_checksum, 0);
    snprintf(name, sizeof name, "agents[%d].preplan_seed_agent", k);
    n = add(f, n, name, U32, &slots[k].preplan_seed_agent, 0);
  }
  return n;
}

#define SLOT_FIELDS 4
#define MAX_FIELDS (32 + SLOT_FIELDS * MAX_AGENTS)

/* Reads SPEC_FILE into @p s (its agents in @p slots); 0, or 2 after one line on stderr. */
static int read_spec(const char* path, cograsp_msg_TrialSpec* s,
                     struct cograsp_msg_AgentSlot* slots) {
  static struct field fields[MAX_FIELDS];
  const size_t nfields = spec_fields(s, slots, fields);
  spec_path = path;
  FILE* in = fopen(path, "r");
  if (!in) return bad("file", "cannot be read");
  char line[8192];
  int code = 0;
  while (code == 0 && fgets(line, sizeof line, in)) {
    ++spec_line;
    size_t len = strlen(line);
    if (len && line[len - 1] == '\n') line[--len] = '\0';
    if (len == 0) continue;
    char* eq = strchr(line, '=');
    if (!eq) {
      code = bad("line", "expected name=value");
      break;
    }
    *eq = '\0';
    size_t i = 0;
    while (i < nfields && strcmp(fields[i].name, line) != 0) ++i;
    code = i < nfields ? set_field(&fields[i], eq + 1) : bad(line, "not a field of TrialSpec");
  }
  fclose(in);
  if (code != 0) return code;
  spec_line = 0;
  /* The common fields, then the slots 0..K-1 of a gapless prefix. */
  const size_t common = nfields - SLOT_FIELDS * MAX_AGENTS;
  for (size_t i = 0; i < common; ++i) {
    if (!fields[i].given) return bad(fields[i].name, "missing");
  }
  uint32_t agents = 0;
  while (agents < MAX_AGENTS && fields[common + SLOT_FIELDS * agents].given) ++agents;
  for (size_t i = common; i < nfields; ++i) {
    const size_t k = (i - common) / SLOT_FIELDS;
    if (fields[i].given != (k < agents))
      return bad(fields[i].name, k < agents ? "missing" : "after a missing slot");
  }
  if (agents < 2) return bad("agents", "expected 2 to 32 slots");
  s->agents._buffer = slots;
  s->agents._length = s->agents._maximum = agents;
  s->agents._release = false;
  return 0;
}

static const char* state_name(cograsp_msg_AgentState state) {
  static const char* names[] = {"AGENT_STARTING", "AGENT_IDLE",         "AGENT_PREPLANNING",
                                "AGENT_READY",    "AGENT_POSTPLANNING", "AGENT_EXECUTED",
                                "AGENT_FAILED",   "AGENT_SHUTDOWN"};
  return (unsigned)state < sizeof names / sizeof names[0] ? names[state] : "unknown";
}

static void print_doubles(const char* name, const double* v, uint32_t n) {
  printf("\"%s\":[", name);
  for (uint32_t i = 0; i < n; ++i) printf("%s%.17g", i ? "," : "", v[i]);
  printf("]");
}

static void print_pose(const struct cograsp_msg_Pose* pose) {
  print_doubles("position", pose->position, 3);
  putchar(',');
  print_doubles("orientation", pose->orientation, 4);
}

static void print_status(const cograsp_msg_AgentStatus* s) {
  const struct cograsp_msg_DecisionReport* r = &s->report;
  printf("{\"topic\":\"agent_status\",\"agent_id\":");
  print_string(s->agent_id);
  printf(",\"hand_id\":");
  print_string(s->hand_id);
  printf(",\"state\":\"%s\",\"trial_id\":", state_name(s->state));
  print_string(s->trial_id);
  printf(
      ",\"attempt\":%u,\"report\":{\"choice\":%d,\"score\":%.17g,\"evaluations\":%lld,"
      "\"exact\":%s,\"monte_carlo_samples\":%u,\"hypotheses\":%u,\"candidates\":%u},"
      "\"message\":",
      s->attempt, r->choice, r->score, (long long)r->evaluations, r->exact ? "true" : "false",
      r->monte_carlo_samples, r->hypotheses, r->candidates);
  print_string(s->message);
  printf("}\n");
}

static void print_hypotheses(const cograsp_msg_Hypotheses* h) {
  printf("{\"topic\":\"hypotheses\",\"agent_id\":");
  print_string(h->agent_id);
  printf(",\"hand_id\":");
  print_string(h->hand_id);
  printf(",\"trial_id\":");
  print_string(h->trial_id);
  printf(",\"attempt\":%u,\"count\":%u,\"hypotheses\":[", h->attempt, h->hypotheses._length);
  for (uint32_t i = 0; i < h->hypotheses._length; ++i) {
    const struct cograsp_msg_Hypothesis* x = &h->hypotheses._buffer[i];
    printf("%s{", i ? "," : "");
    print_pose(&x->pose_op);
    putchar(',');
    print_doubles("joints", x->joints._buffer, x->joints._length);
    printf(",\"quality_nts\":%.17g,\"quality_ts\":%.17g}", x->quality_nts, x->quality_ts);
  }
  printf("]}\n");
}

static void print_executed(const cograsp_msg_ExecutedGrasp* e) {
  printf("{\"topic\":\"executed_grasp\",\"agent_id\":");
  print_string(e->agent_id);
  printf(",\"trial_id\":");
  print_string(e->trial_id);
  printf(",\"attempt\":%u,\"hypothesis_index\":%u,", e->attempt, e->hypothesis_index);
  print_pose(&e->pose_op);
  putchar(',');
  print_doubles("joints", e->joints._buffer, e->joints._length);
  printf(",\"contacts\":%u}\n", e->contacts._length);
}

/* What has arrived from one agent of the spec, for the spec's trial and attempt. */
struct progress {
  int hypotheses, executed_grasp, executed_status, failed;
};

/* The slot index of @p agent_id in @p s for the spec's trial and attempt, or -1. */
static int slot_of(const cograsp_msg_TrialSpec* s, const char* agent_id, const char* trial_id,
                   uint32_t attempt) {
  if (strcmp(trial_id, s->trial_id) != 0 || attempt != s->attempt) return -1;
  for (uint32_t k = 0; k < s->agents._length; ++k) {
    if (strcmp(s->agents._buffer[k].agent_id, agent_id) == 0) return (int)k;
  }
  return -1;
}

static int fail(const char* what, dds_return_t code) {
  fprintf(stderr, "announce_trial: %s: %s\n", what, dds_strretcode(code));
  return 2;
}

int main(int argc, char** argv) {
  if (argc != 4) {
    fprintf(stderr, "usage: announce_trial DOMAIN SPEC_FILE TIMEOUT_S\n");
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const double timeout_s = atof(argv[3]);
  static struct cograsp_msg_AgentSlot slots[MAX_AGENTS];
  cograsp_msg_TrialSpec spec;
  memset(&spec, 0, sizeof spec);
  const int read = read_spec(argv[2], &spec, slots);
  if (read != 0) return read;

  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) return fail("dds_create_participant", participant);
  /* Readers: reliable, transient local, keep all (each agent's writers keep
   * what they published for late readers); writer: reliable, transient local,
   * keep last 1, as a TrialSpec writer offers. Plain CDR (XCDR1). */
  dds_qos_t* qos = reliable_transient_keep_all_qos();
  const dds_topic_descriptor_t descs[3] = {
      ros2_descriptor(&cograsp_msg_AgentStatus_desc, "cograsp::msg::dds_::AgentStatus_"),
      ros2_descriptor(&cograsp_msg_Hypotheses_desc, "cograsp::msg::dds_::Hypotheses_"),
      ros2_descriptor(&cograsp_msg_ExecutedGrasp_desc, "cograsp::msg::dds_::ExecutedGrasp_")};
  const char* names[3] = {"rt/cograsp/agent_status", "rt/cograsp/hypotheses",
                          "rt/cograsp/executed_grasp"};
  dds_entity_t readers[3];
  const dds_entity_t waitset = dds_create_waitset(participant);
  for (int i = 0; i < 3; ++i) {
    const dds_entity_t topic = dds_create_topic(participant, &descs[i], names[i], NULL, NULL);
    if (topic < 0) return fail("dds_create_topic", topic);
    readers[i] = dds_create_reader(participant, topic, qos, NULL);
    if (readers[i] < 0) return fail("dds_create_reader", readers[i]);
    const dds_entity_t readable = dds_create_readcondition(readers[i], DDS_ANY_STATE);
    dds_waitset_attach(waitset, readable, readers[i]);
  }
  const dds_topic_descriptor_t spec_desc =
      ros2_descriptor(&cograsp_msg_TrialSpec_desc, "cograsp::msg::dds_::TrialSpec_");
  const dds_entity_t spec_topic =
      dds_create_topic(participant, &spec_desc, "rt/cograsp/trial_spec", NULL, NULL);
  if (spec_topic < 0) return fail("dds_create_topic", spec_topic);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  const dds_entity_t writer = dds_create_writer(participant, spec_topic, qos, NULL);
  dds_delete_qos(qos);
  if (writer < 0) return fail("dds_create_writer", writer);
  const dds_return_t written = dds_write(writer, &spec);
  if (written != DDS_RETCODE_OK) return fail("dds_write", written);

  struct progress seen[MAX_AGENTS];
  memset(seen, 0, sizeof seen);
  const uint32_t agents = spec.agents._length;
  const dds_time_t deadline = dds_time() + (dds_duration_t)(timeout_s * 1e9);
  int code = 1;
  while (code == 1 && dds_time() < deadline) {
    dds_waitset_wait_until(waitset, NULL, 0, deadline);
    for (int i = 0; i < 3; ++i) {
      void* samples[8] = {NULL};
      dds_sample_info_t info[8];
      dds_return_t n;
      while ((n = dds_take(readers[i], samples, info, 8, 8)) > 0) {
        for (dds_return_t k = 0; k < n; ++k) {
          if (!info[k].valid_data) continue;
          int slot = -1;
          if (i == 0) {
            const cograsp_msg_AgentStatus* s = samples[k];
            print_status(s);
            slot = slot_of(&spec, s->agent_id, s->trial_id, s->attempt);
            if (slot >= 0 && s->state == cograsp_msg_AGENT_EXECUTED) seen[slot].executed_status = 1;
            if (slot >= 0 && s->state == cograsp_msg_AGENT_FAILED) seen[slot].failed = 1;
          } else if (i == 1) {
            const cograsp_msg_Hypotheses* h = samples[k];
            print_hypotheses(h);
            slot = slot_of(&spec, h->agent_id, h->trial_id, h->attempt);
            if (slot >= 0) seen[slot].hypotheses = 1;
          } else {
            const cograsp_msg_ExecutedGrasp* e = samples[k];
            print_executed(e);
            slot = slot_of(&spec, e->agent_id, e->trial_id, e->attempt);
            if (slot >= 0) seen[slot].executed_grasp = 1;
          }
        }
        fflush(stdout);
        dds_return_loan(readers[i], samples, n);
      }
      if (n < 0) return fail("dds_take", n);
    }
    int finished = 1, failed = 0;
    for (uint32_t k = 0; k < agents; ++k) {
      const struct progress* p = &seen[k];
      finished =
          finished && (p->failed || (p->hypotheses && p->executed_grasp && p->executed_status));
      failed = failed || p->failed;
    }
    if (finished) code = failed ? 3 : 0;
  }
  dds_delete(participant);
  if (code == 1)
    fprintf(stderr, "announce_trial: not every agent finished within %g s\n", timeout_s);
  return code;
}
