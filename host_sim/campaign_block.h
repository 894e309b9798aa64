/*
 * campaign_block.h -- the block file of igi-campaign-block (format version
 * 2, docs/campaign.md):
 *     line 1 "IGICAMP 1\n";
 *     line 2 one JSON object, the header, on one line, then "\n";
 *     then the arrays, raw IEEE-754 binary64 little-endian, concatenated in
 *     the header's "arrays" order, each row-major; an array's "offset" is
 *     in bytes from the first byte after line 2.
 * Header keys: format, version, software_version, precision, scenario,
 * sets, linearization, designs, seed_first, seed_count, n_ok, runs (seed,
 * status, error), n_cycles, windows (pre_jam_start_s, jam), states, groups,
 * run_fields, arrays (name, shape, offset).  Strings are JSON-escaped
 * (camp_block_json_str: the header is valid UTF-8 whatever bytes a
 * message holds);
 * numbers that are not finite are written null.
 *
 * The arrays are written as the host's doubles: a big-endian host is
 * refused at compile time where the compiler says its byte order, else at
 * run time (camp_block_host_ok).
 */
#ifndef IGI_SIM_CAMPAIGN_BLOCK_H
#define IGI_SIM_CAMPAIGN_BLOCK_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "campaign_stats.h"
#include "scenario.h"

#define CAMP_BLOCK_MAGIC "IGICAMP 1\n"
/* 2: the groups per design (design D's accelerometer group) and the baro
 * NIS; a version-1 reader refuses it by the header's version. */
#define CAMP_BLOCK_VERSION 2

#define CAMP_ERR_IO (-12)     /* a write, flush, close or rename failed */
#define CAMP_ERR_HOST (-13)   /* doubles are not little-endian IEEE-754 binary64 */

/* What the header says besides the block's own sums. */
typedef struct camp_block_meta {
    const char *scenario;           /* the path as given */
    const char *const *sets;        /* "KEY=VALUE" as given */
    size_t n_sets;
    igi_linearization lin;
    uint64_t seed_first;
    size_t seed_count;
    double pre_jam_start_s;         /* windows.pre_jam_start_s (NaN: unknown) */
    const sim_jam_window *jam;      /* the scenario's jamming windows */
    size_t n_jam;
} camp_block_meta;

/* 1 when doubles are little-endian IEEE-754 binary64 (what the format
 * stores), else 0. */
int camp_block_host_ok(void);

/* The header's software_version (igi_version_get's string, "unknown" if
 * it fails) and precision ("double" | "float", the filter's) of this build
 * (static strings; also igi-campaign-block --version). */
void camp_block_build(const char **version, const char **precision);

/* The header's JSON values, also for other files of the same framing
 * (igi-covariance).  A string: s (NULL: "") with valid UTF-8 sequences as
 * they are; '"' and '\\' escaped; \n, \t, \r and the other control
 * characters (and DEL) as escapes; every byte that does not start a valid
 * UTF-8 sequence (invalid, or cut short, e.g. a message truncated by
 * snprintf inside a multibyte character) as \ufffd.  A number: %.17g, null
 * when not finite.  Write errors show in ferror(fp). */
void camp_block_json_str(FILE *fp, const char *s);
void camp_block_json_num(FILE *fp, double v);

/* The parts of the header the campaign block and igi-covariance's file
 * share (docs/campaign.md), each without a separating comma:
 * camp_block_json_head opens the object with "format" (FORMAT), "version",
 * "software_version", "precision" (camp_block_build), "scenario", "sets",
 * "linearization" and "designs" (those with design_on[d]);
 * camp_block_json_windows writes "windows" (pre_jam_start_s, the jamming
 * windows); camp_block_json_states writes "states" (n_states[d] names of
 * each design on) and "groups" ({design: {group: [state indices]}}, the
 * design's camp_groups in order). */
void camp_block_json_head(FILE *fp, const char *format, const char *scenario,
                          const char *const *sets, size_t n_sets, igi_linearization lin,
                          const int design_on[MIS_N_DESIGNS]);
void camp_block_json_windows(FILE *fp, double pre_jam_start_s, const sim_jam_window *jam,
                             size_t n_jam);
void camp_block_json_states(FILE *fp, const int design_on[MIS_N_DESIGNS],
                            const size_t n_states[MIS_N_DESIGNS]);

/* Write the block to fp.  Returns MIS_OK, CAMP_ERR_ARG (NULL, a run count
 * that is not seed_count), CAMP_ERR_HOST or CAMP_ERR_IO (message in err). */
int camp_block_write(FILE *fp, const camp_block *b, const camp_block_meta *meta, char *err,
                     size_t errlen);

/* Write the block to path: "-" is stdout (flushed); any other path is
 * written to path.tmp, flushed and closed, then renamed to path (the
 * temporary removed on failure).  Returns as camp_block_write. */
int camp_block_write_path(const char *path, const camp_block *b, const camp_block_meta *meta,
                          char *err, size_t errlen);

#endif /* IGI_SIM_CAMPAIGN_BLOCK_H */
