/* ifom_cyclone_monitor: a foreign-vendor reader (Eclipse Cyclone DDS) of the
 * simulator's ifom/vehicle/state topic, built from the same idl/ifom.idl with
 * Cyclone's idlc. It proves that our Fast DDS writers speak standard RTPS and shows
 * what a monitoring tool needs (docs/interoperability.md).
 *
 *   ifom_cyclone_monitor --domain N [--count N] [--timeout S] [--typeinfo]
 *
 * Prints one line per sample on stdout: "vehicle_id step position_m speed_mps".
 * Exits 0 when at least --count samples arrived before --timeout, 1 otherwise.
 * With --typeinfo it also reports, for each matched writer, whether its discovery
 * data carried XTypes type information ("TYPEINFO writer=... present=yes|no") and
 * whether Cyclone could resolve that type through the type lookup service
 * ("TYPELOOKUP ... rc=..."). Diagnostics go to stderr.
 *
 * Configuration: when CYCLONEDDS_URI is set it is used as is; otherwise a built-in
 * configuration is used (shared memory off, UDP, interface from --interface, default
 * automatic). */
#include "ifom.h"

#include <dds/dds.h>

#include <errno.h>
#include <inttypes.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_SAMPLES 16
#define MAX_WRITERS 16

struct options {
  uint32_t domain;
  uint32_t count;
  double timeout_s;
  const char *topic;
  const char *interface_address; /* NULL: Cyclone picks the interface */
  bool typeinfo;
};

static void usage(const char *argv0) {
  printf("Usage: %s [--domain N] [--count N] [--timeout S] [--topic NAME]\n"
         "          [--interface ADDRESS] [--typeinfo]\n"
         "Cyclone DDS reader of ifom::msg::VehicleState (reliable, transient local, XCDR1).\n"
         "  --domain     DDS domain id (default 0)\n"
         "  --count      exit 0 after this many samples (default 10)\n"
         "  --timeout    give up after this many seconds, exit 1 (default 10)\n"
         "  --topic      topic name (default ifom/vehicle/state)\n"
         "  --interface  network interface address for Cyclone, e.g. 127.0.0.1\n"
         "               (ignored when CYCLONEDDS_URI is set)\n"
         "  --typeinfo   report the XTypes type information of matched writers\n"
         "Output: one line per sample 'vehicle_id step position_m speed_mps'.\n",
         argv0);
}

static bool parse_u32(const char *text, uint32_t *out) {
  char *end = NULL;
  errno = 0;
  unsigned long v = strtoul(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || text[0] == '-' || v > UINT32_MAX)
    return false;
  *out = (uint32_t)v;
  return true;
}

/* Returns 0 to run, 1 for --help, -1 on error. */
static int parse_options(int argc, char **argv, struct options *opt) {
  opt->domain = 0;
  opt->count = 10;
  opt->timeout_s = 10.0;
  opt->topic = "ifom/vehicle/state";
  opt->interface_address = NULL;
  opt->typeinfo = false;
  for (int i = 1; i < argc; i++) {
    const char *arg = argv[i];
    if (strcmp(arg, "-h") == 0 || strcmp(arg, "--help") == 0)
      return 1;
    if (strcmp(arg, "--typeinfo") == 0) {
      opt->typeinfo = true;
      continue;
    }
    if (i + 1 >= argc) {
      fprintf(stderr, "ifom_cyclone_monitor: missing value after %s\n", arg);
      return -1;
    }
    const char *value = argv[++i];
    bool ok = true;
    if (strcmp(arg, "--domain") == 0) {
      ok = parse_u32(value, &opt->domain) && opt->domain <= 232;
    } else if (strcmp(arg, "--count") == 0) {
      ok = parse_u32(value, &opt->count);
    } else if (strcmp(arg, "--timeout") == 0) {
      char *end = NULL;
      opt->timeout_s = strtod(value, &end);
      ok = end != value && *end == '\0' && opt->timeout_s > 0.0;
    } else if (strcmp(arg, "--topic") == 0) {
      opt->topic = value;
    } else if (strcmp(arg, "--interface") == 0) {
      opt->interface_address = value;
    } else {
      fprintf(stderr, "ifom_cyclone_monitor: unknown option %s\n", arg);
      return -1;
    }
    if (!ok) {
      fprintf(stderr, "ifom_cyclone_monitor: invalid value for %s: '%s'\n", arg, value);
      return -1;
    }
  }
  return 0;
}

/* The domain, with the built-in configuration unless CYCLONEDDS_URI is set. */
static dds_entity_t create_domain(const struct options *opt) {
  const char *uri = getenv("CYCLONEDDS_URI");
  if (uri != NULL && uri[0] != '\0') {
    /* dds_create_domain(id, NULL) would use the defaults, not the environment */
    fprintf(stderr, "ifom_cyclone_monitor: configuration from CYCLONEDDS_URI\n");
    return dds_create_domain(opt->domain, uri);
  }
  char config[512];
  char interfaces[160] = "";
  if (opt->interface_address != NULL) {
    snprintf(interfaces, sizeof interfaces,
             "<Interfaces><NetworkInterface address=\"%s\"/></Interfaces>", opt->interface_address);
  }
  /* Shared memory (iceoryx) off: a Fast DDS peer cannot use it anyway, and the data
   * must go over standard RTPS/UDP. */
  snprintf(config, sizeof config,
           "<CycloneDDS><Domain id=\"any\"><General>%s</General>"
           "<SharedMemory><Enable>false</Enable></SharedMemory>"
           "</Domain></CycloneDDS>",
           interfaces);
  return dds_create_domain(opt->domain, config);
}

/* For each newly matched writer: does its discovery data carry type information,
 * and can Cyclone resolve the type from it (type lookup service)? */
static void report_typeinfo(dds_entity_t participant, dds_entity_t reader,
                            dds_instance_handle_t *seen, size_t *n_seen) {
  dds_instance_handle_t handles[MAX_WRITERS];
  dds_return_t n = dds_get_matched_publications(reader, handles, MAX_WRITERS);
  for (dds_return_t i = 0; i < n; i++) {
    bool known = false;
    for (size_t j = 0; j < *n_seen; j++)
      known = known || seen[j] == handles[i];
    if (known || *n_seen >= MAX_WRITERS)
      continue;
    seen[(*n_seen)++] = handles[i];
    dds_builtintopic_endpoint_t *ep = dds_get_matched_publication_data(reader, handles[i]);
    if (ep == NULL)
      continue;
    const dds_typeinfo_t *type_info = NULL;
    dds_return_t rc = dds_builtintopic_get_endpoint_type_info(ep, &type_info);
    const bool present = rc == DDS_RETCODE_OK && type_info != NULL;
    printf("TYPEINFO writer=%016" PRIx64 " topic=%s type=%s present=%s\n", handles[i],
           ep->topic_name, ep->type_name, present ? "yes" : "no");
    if (present) {
      dds_topic_descriptor_t *descriptor = NULL;
      rc = dds_create_topic_descriptor(DDS_FIND_SCOPE_GLOBAL, participant, type_info, DDS_SECS(3),
                                       &descriptor);
      printf("TYPELOOKUP writer=%016" PRIx64 " rc=%s", handles[i], dds_strretcode(rc));
      if (rc == DDS_RETCODE_OK) {
        printf(" resolved_type=%s", descriptor->m_typename);
        dds_delete_topic_descriptor(descriptor);
      }
      printf("\n");
    }
    fflush(stdout);
    dds_builtintopic_free_endpoint(ep);
  }
}

static int run(const struct options *opt) {
  dds_entity_t domain = create_domain(opt);
  if (domain < 0) {
    fprintf(stderr, "ifom_cyclone_monitor: cannot create domain %" PRIu32 ": %s\n", opt->domain,
            dds_strretcode(domain));
    return 1;
  }
  dds_entity_t participant = dds_create_participant(opt->domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "ifom_cyclone_monitor: cannot create participant: %s\n",
            dds_strretcode(participant));
    dds_delete(domain);
    return 1;
  }
  int result = 1;
  dds_entity_t topic =
      dds_create_topic(participant, &ifom_msg_VehicleState_desc, opt->topic, NULL, NULL);
  /* What our step_data_writer offers: reliable, transient local, keep-last history,
   * plain CDR (XCDR1, what Fast DDS 2.9 writes for final types). */
  dds_qos_t *qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 64);
  const dds_data_representation_id_t representation = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &representation);
  dds_entity_t reader = topic < 0 ? topic : dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (reader < 0) {
    fprintf(stderr, "ifom_cyclone_monitor: cannot create topic/reader: %s\n",
            dds_strretcode(reader));
    goto done;
  }
  dds_set_status_mask(reader, DDS_DATA_AVAILABLE_STATUS | DDS_SUBSCRIPTION_MATCHED_STATUS);
  dds_entity_t waitset = dds_create_waitset(participant);
  dds_waitset_attach(waitset, reader, reader);
  fprintf(stderr,
          "ifom_cyclone_monitor: domain %" PRIu32 ", topic %s, type %s, waiting for %" PRIu32
          " samples (timeout %.1f s)\n",
          opt->domain, opt->topic, ifom_msg_VehicleState_desc.m_typename, opt->count,
          opt->timeout_s);

  const dds_time_t deadline = dds_time() + (dds_duration_t)(opt->timeout_s * 1e9);
  dds_instance_handle_t seen[MAX_WRITERS];
  size_t n_seen = 0;
  uint32_t received = 0;
  void *samples[MAX_SAMPLES] = {NULL};
  dds_sample_info_t infos[MAX_SAMPLES];
  while (received < opt->count && dds_time() < deadline) {
    dds_waitset_wait_until(waitset, NULL, 0, deadline);
    uint32_t status = 0;
    dds_take_status(reader, &status, DDS_SUBSCRIPTION_MATCHED_STATUS);
    if (status != 0) {
      dds_subscription_matched_status_t matched;
      dds_get_subscription_matched_status(reader, &matched);
      fprintf(stderr, "ifom_cyclone_monitor: matched writers: %" PRIu32 "\n",
              matched.current_count);
      if (opt->typeinfo)
        report_typeinfo(participant, reader, seen, &n_seen);
    }
    dds_return_t n;
    while ((n = dds_take(reader, samples, infos, MAX_SAMPLES, MAX_SAMPLES)) > 0) {
      for (dds_return_t i = 0; i < n; i++) {
        if (!infos[i].valid_data)
          continue;
        const ifom_msg_VehicleState *s = samples[i];
        printf("%s %" PRIu32 " %.3f %.3f\n", s->vehicle_id, s->step, s->position_m, s->speed_mps);
        received++;
      }
      fflush(stdout);
      dds_return_loan(reader, samples, n);
    }
  }
  /* Stay a moment so that the acknowledgments of the last samples reach the writer
   * (Cyclone answers heartbeats from its own threads). */
  dds_sleepfor(DDS_MSECS(500));
  fprintf(stderr, "ifom_cyclone_monitor: received %" PRIu32 " of %" PRIu32 " samples\n", received,
          opt->count);
  result = received >= opt->count ? 0 : 1;
done:
  dds_delete(participant);
  dds_delete(domain);
  return result;
}

int main(int argc, char **argv) {
  struct options opt;
  const int parsed = parse_options(argc, argv, &opt);
  if (parsed != 0) {
    if (parsed > 0)
      usage(argv[0]);
    else
      fprintf(stderr, "see %s --help\n", argv[0]);
    return parsed > 0 ? 0 : 1;
  }
  return run(&opt);
}
