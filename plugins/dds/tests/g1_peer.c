/* A fake, ideal G1 on DDS, for integration tests of the pamor::dds library and the programs built
 * on it. Plain C on idlc's generated unitree_hg types and libddsc only: no pamor code, and its own
 * CRC written from Unitree's documented algorithm, so that it is an independent peer.
 *
 * usage: g1_peer --domain N [--iface NAME] --duration S --log OUT.csv [--initial "q0,...,q28"]
 *                [--rate HZ] [--stale-after S] [--bad-crc-after S] [--simulator] [--mode-machine N]
 *
 * It publishes rt/lowstate at --rate (default 500 Hz): mode_machine 5 (or --mode-machine), mode_pr 0, tick in ms since
 * start, joint q from --initial (default all 0), a correct CRC (a wrong one from --bad-crc-after
 * seconds on; nothing at all from --stale-after seconds on), reserve[0] = "PSIM" only with
 * --simulator. It subscribes to rt/lowcmd and rt/arm_sdk and behaves as an ideal robot: each
 * enabled motor's reported q becomes the commanded q at once (rt/lowcmd: all 29 motors, only with a
 * correct CRC, as the robot drops the others; rt/arm_sdk: motors 12..28, blended by the weight in
 * motor_cmd[29].q as q = (1 - w) q_initial + w q_cmd).
 *
 * Every received message is one CSV row: t_s (monotonic, since start), topic (lowcmd|arm_sdk),
 * crc_ok (its own recomputation over a zeroed copy built field by field), mode_pr, mode_machine,
 * weight, then q_i, dq_i, kp_i, kd_i, tau_i, mode_i for i = 0..28. It stops after --duration
 * seconds or on SIGTERM / SIGINT, flushes the log and prints one summary line.
 * Exit status: 0 done, 1 DDS or file error, 2 usage error. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "dds/dds.h"
#include "unitree_hg.h"

#define NUM_JOINTS 29
#define FIRST_ARM_SDK_JOINT 12
#define WEIGHT_SLOT 29
#define MOTOR_SLOTS 35
#define SIMULATOR_SIGNATURE 0x4D495350u
#define TAKE_BATCH 16

typedef unitree_hg_msg_dds__LowCmd_ LowCmd;
typedef unitree_hg_msg_dds__LowState_ LowState;

static volatile sig_atomic_t g_stop = 0;
static void on_signal(int sig) {
  (void)sig;
  g_stop = 1;
}

/* Unitree's CRC-32: polynomial 0x04C11DB7, initial value 0xFFFFFFFF, each 32-bit little-endian word
 * fed most significant bit first, no reflection, no final xor, over all words but the last (the
 * CRC itself). Words are copied out with memcpy (no type punning through pointers). */
static uint32_t crc32_words(const void* data, size_t size) {
  const unsigned char* p = (const unsigned char*)data;
  size_t words = size / 4, w;
  uint32_t crc = 0xFFFFFFFFu;
  for (w = 0; w + 1 < words; ++w) {
    uint32_t word;
    int bit;
    memcpy(&word, p + 4 * w, 4);
    for (bit = 31; bit >= 0; --bit) {
      uint32_t top = crc & 0x80000000u;
      crc <<= 1;
      if (top ^ (((word >> bit) & 1u) << 31)) crc ^= 0x04C11DB7u;
    }
  }
  return crc;
}

/* The CRC a received command should carry: its fields copied one by one into a zeroed struct, so
 * that whatever the middleware left in the padding does not count. */
static int lowcmd_crc_ok(const LowCmd* in) {
  LowCmd c;
  int i;
  memset(&c, 0, sizeof c);
  c.mode_pr = in->mode_pr;
  c.mode_machine = in->mode_machine;
  for (i = 0; i < MOTOR_SLOTS; ++i) {
    c.motor_cmd[i].mode = in->motor_cmd[i].mode;
    c.motor_cmd[i].q = in->motor_cmd[i].q;
    c.motor_cmd[i].dq = in->motor_cmd[i].dq;
    c.motor_cmd[i].tau = in->motor_cmd[i].tau;
    c.motor_cmd[i].kp = in->motor_cmd[i].kp;
    c.motor_cmd[i].kd = in->motor_cmd[i].kd;
    c.motor_cmd[i].reserve = in->motor_cmd[i].reserve;
  }
  for (i = 0; i < 4; ++i) c.reserve[i] = in->reserve[i];
  return crc32_words(&c, sizeof c) == in->crc;
}

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void usage(const char* why) {
  fprintf(stderr,
          "g1_peer: %s\nusage: g1_peer --domain N [--iface NAME] --duration S --log OUT.csv "
          "[--initial \"q0,...,q28\"] [--rate HZ] [--stale-after S] [--bad-crc-after S] [--simulator]\n",
          why);
  exit(2);
}

static double parse_number(const char* s, const char* option) {
  char* end = NULL;
  double v = strtod(s, &end);
  if (end == s || *end != '\0' || !isfinite(v)) {
    fprintf(stderr, "g1_peer: %s: not a number: '%s'\n", option, s);
    exit(2);
  }
  return v;
}

static void parse_initial(const char* s, float* q) {
  const char* p = s;
  int i;
  for (i = 0; i < NUM_JOINTS; ++i) {
    char* end = NULL;
    double v = strtod(p, &end);
    if (end == p || !isfinite(v)) usage("--initial: expected 29 comma-separated numbers");
    q[i] = (float)v;
    p = end;
    if (i + 1 < NUM_JOINTS) {
      if (*p != ',') usage("--initial: expected 29 comma-separated numbers");
      ++p;
    }
  }
  if (*p != '\0') usage("--initial: more than 29 numbers");
}

static dds_entity_t check(dds_entity_t e, const char* what) {
  if (e < 0) {
    fprintf(stderr, "g1_peer: %s: %s\n", what, dds_strretcode(e));
    exit(1);
  }
  return e;
}

static void log_row(FILE* f, double t, const char* topic, int crc_ok, const LowCmd* m) {
  int i;
  fprintf(f, "%.6f,%s,%d,%u,%u,%.9g", t, topic, crc_ok, (unsigned)m->mode_pr, (unsigned)m->mode_machine,
          (double)m->motor_cmd[WEIGHT_SLOT].q);
  for (i = 0; i < NUM_JOINTS; ++i) {
    const unitree_hg_msg_dds__MotorCmd_* c = &m->motor_cmd[i];
    fprintf(f, ",%.9g,%.9g,%.9g,%.9g,%.9g,%u", (double)c->q, (double)c->dq, (double)c->kp, (double)c->kd,
            (double)c->tau, (unsigned)c->mode);
  }
  fputc('\n', f);
}

int main(int argc, char** argv) {
  long domain = -1;
  const char* iface = NULL;
  const char* log_path = NULL;
  double duration = -1.0, rate = 500.0, stale_after = -1.0, bad_crc_after = -1.0;
  int simulator = 0;
  long mode_machine = 5;
  float q_initial[NUM_JOINTS] = {0}, q[NUM_JOINTS];
  int i;
  for (i = 1; i < argc; ++i) {
    const char* a = argv[i];
    if (strcmp(a, "--simulator") == 0) {
      simulator = 1;
      continue;
    }
    if (i + 1 >= argc) usage("an option is missing its value");
    if (strcmp(a, "--domain") == 0) domain = (long)parse_number(argv[++i], a);
    else if (strcmp(a, "--iface") == 0) iface = argv[++i];
    else if (strcmp(a, "--duration") == 0) duration = parse_number(argv[++i], a);
    else if (strcmp(a, "--log") == 0) log_path = argv[++i];
    else if (strcmp(a, "--initial") == 0) parse_initial(argv[++i], q_initial);
    else if (strcmp(a, "--rate") == 0) rate = parse_number(argv[++i], a);
    else if (strcmp(a, "--stale-after") == 0) stale_after = parse_number(argv[++i], a);
    else if (strcmp(a, "--bad-crc-after") == 0) bad_crc_after = parse_number(argv[++i], a);
    else if (strcmp(a, "--mode-machine") == 0) mode_machine = (long)parse_number(argv[++i], a);
    else {
      fprintf(stderr, "g1_peer: unknown option '%s'\n", a);
      usage("see above");
    }
  }
  if (domain < 0 || domain > 232) usage("--domain 0..232 is required");
  if (mode_machine < 0 || mode_machine > 255) usage("--mode-machine must be in 0..255");
  if (duration <= 0.0) usage("--duration S > 0 is required");
  if (log_path == NULL) usage("--log OUT.csv is required");
  if (!(rate > 0.0 && rate <= 10000.0)) usage("--rate must be in (0, 10000]");
  memcpy(q, q_initial, sizeof q);

  FILE* log = fopen(log_path, "w");
  if (log == NULL) {
    fprintf(stderr, "g1_peer: cannot write %s\n", log_path);
    return 1;
  }
  setvbuf(log, NULL, _IOFBF, 1 << 20);
  fputs("t_s,topic,crc_ok,mode_pr,mode_machine,weight", log);
  for (i = 0; i < NUM_JOINTS; ++i) fprintf(log, ",q_%d,dq_%d,kp_%d,kd_%d,tau_%d,mode_%d", i, i, i, i, i, i);
  fputc('\n', log);

  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigaction(SIGTERM, &sa, NULL);
  sigaction(SIGINT, &sa, NULL);

  dds_entity_t dom = 0;
  if (iface != NULL && iface[0] != '\0') {
    char xml[512];
    snprintf(xml, sizeof xml,
             "<CycloneDDS><Domain Id=\"any\"><General><Interfaces><NetworkInterface name=\"%s\"/>"
             "</Interfaces></General></Domain></CycloneDDS>",
             iface);
    dom = check(dds_create_domain((dds_domainid_t)domain, xml), "create domain");
  }
  dds_entity_t participant = check(dds_create_participant((dds_domainid_t)domain, NULL, NULL), "create participant");
  dds_entity_t t_state = check(
      dds_create_topic(participant, &unitree_hg_msg_dds__LowState__desc, "rt/lowstate", NULL, NULL), "topic rt/lowstate");
  dds_entity_t t_cmd = check(
      dds_create_topic(participant, &unitree_hg_msg_dds__LowCmd__desc, "rt/lowcmd", NULL, NULL), "topic rt/lowcmd");
  dds_entity_t t_arm = check(
      dds_create_topic(participant, &unitree_hg_msg_dds__LowCmd__desc, "rt/arm_sdk", NULL, NULL), "topic rt/arm_sdk");

  /* As unitree_sdk2 does with CycloneDDS's defaults: a reliable writer, best-effort readers. The
   * readers keep a deep history so that every message is logged even when several arrive at once. */
  dds_qos_t* wq = dds_create_qos();
  dds_qset_reliability(wq, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(wq, DDS_HISTORY_KEEP_LAST, 1);
  dds_entity_t w_state = check(dds_create_writer(participant, t_state, wq, NULL), "writer rt/lowstate");
  dds_delete_qos(wq);
  dds_qos_t* rq = dds_create_qos();
  dds_qset_reliability(rq, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(rq, DDS_HISTORY_KEEP_LAST, 1000);
  dds_entity_t r_cmd = check(dds_create_reader(participant, t_cmd, rq, NULL), "reader rt/lowcmd");
  dds_entity_t r_arm = check(dds_create_reader(participant, t_arm, rq, NULL), "reader rt/arm_sdk");
  dds_delete_qos(rq);

  dds_entity_t ws = check(dds_create_waitset(participant), "waitset");
  dds_entity_t c_cmd = check(dds_create_readcondition(r_cmd, DDS_ANY_STATE), "read condition");
  dds_entity_t c_arm = check(dds_create_readcondition(r_arm, DDS_ANY_STATE), "read condition");
  check(dds_waitset_attach(ws, c_cmd, r_cmd), "attach");
  check(dds_waitset_attach(ws, c_arm, r_arm), "attach");

  static LowCmd samples[TAKE_BATCH];
  void* buffers[TAKE_BATCH];
  dds_sample_info_t infos[TAKE_BATCH];
  static LowState st;
  long n_cmd = 0, n_arm = 0, bad_cmd = 0, bad_arm = 0, published = 0;
  const double period = 1.0 / rate;
  const double start = now_s();
  double next_publish = 0.0;

  while (!g_stop) {
    double t = now_s() - start;
    if (t >= duration) break;
    if (t >= next_publish) {
      if (stale_after < 0.0 || t < stale_after) {
        memset(&st, 0, sizeof st);
        st.mode_pr = 0;
        st.mode_machine = (uint8_t)mode_machine;
        st.tick = (uint32_t)(t * 1000.0);
        st.imu_state.quaternion[0] = 1.0f;
        st.imu_state.accelerometer[2] = 9.81f;
        for (i = 0; i < NUM_JOINTS; ++i) {
          st.motor_state[i].mode = 1;
          st.motor_state[i].q = q[i];
        }
        if (simulator) st.reserve[0] = SIMULATOR_SIGNATURE;
        st.crc = crc32_words(&st, sizeof st);
        if (bad_crc_after >= 0.0 && t >= bad_crc_after) st.crc ^= 0x1u;
        if (dds_write(w_state, &st) == DDS_RETCODE_OK) ++published;
      }
      next_publish += period;
      if (next_publish < t) next_publish = t + period; /* fell behind: do not burst */
    }
    /* Sleep until data arrives or the next publication, at most 50 ms (to notice signals). */
    double wait = next_publish - (now_s() - start);
    if (wait > 0.05) wait = 0.05;
    if (wait > 0.0) dds_waitset_wait(ws, NULL, 0, (dds_duration_t)(wait * 1e9));

    int k;
    for (k = 0; k < 2; ++k) {
      const dds_entity_t reader = k == 0 ? r_cmd : r_arm;
      const char* topic = k == 0 ? "lowcmd" : "arm_sdk";
      for (;;) {
        int j;
        for (j = 0; j < TAKE_BATCH; ++j) buffers[j] = &samples[j];
        const dds_return_t n = dds_take(reader, buffers, infos, TAKE_BATCH, TAKE_BATCH);
        if (n <= 0) break;
        const double tr = now_s() - start;
        for (j = 0; j < n; ++j) {
          if (!infos[j].valid_data) continue;
          const LowCmd* m = &samples[j];
          const int ok = lowcmd_crc_ok(m);
          log_row(log, tr, topic, ok, m);
          if (k == 0) {
            ++n_cmd;
            if (!ok) {
              ++bad_cmd;
              continue; /* the robot drops a lowcmd with a wrong CRC */
            }
            for (i = 0; i < NUM_JOINTS; ++i)
              if (m->motor_cmd[i].mode != 0 && isfinite(m->motor_cmd[i].q)) q[i] = m->motor_cmd[i].q;
          } else {
            ++n_arm;
            if (!ok) ++bad_arm; /* counted, but the arm SDK needs no CRC */
            float w = m->motor_cmd[WEIGHT_SLOT].q;
            if (!isfinite(w)) continue;
            w = w < 0.0f ? 0.0f : (w > 1.0f ? 1.0f : w);
            for (i = FIRST_ARM_SDK_JOINT; i < NUM_JOINTS; ++i)
              if (m->motor_cmd[i].mode != 0 && isfinite(m->motor_cmd[i].q))
                q[i] = (1.0f - w) * q_initial[i] + w * m->motor_cmd[i].q;
          }
        }
        if (n < TAKE_BATCH) break;
      }
    }
  }

  const int write_failed = fflush(log) != 0 || ferror(log);
  fclose(log);
  dds_delete(participant);
  if (dom > 0) dds_delete(dom);
  printf("g1_peer: lowcmd %ld (crc failures %ld), arm_sdk %ld (crc failures %ld), lowstate published %ld%s\n", n_cmd,
         bad_cmd, n_arm, bad_arm, published, g_stop ? ", stopped by signal" : "");
  fflush(stdout);
  if (write_failed) {
    fprintf(stderr, "g1_peer: writing %s failed\n", log_path);
    return 1;
  }
  return 0;
}
