/*
 * summary_json.h -- the mission consumer that writes summary.json
 * (docs/results.md) at the end of the run, from the run's facts and the
 * figures of a statistics consumer registered before it.
 */
#ifndef IGI_SIM_SUMMARY_JSON_H
#define IGI_SIM_SUMMARY_JSON_H

#include <stdio.h>

#include "mission_stats.h"

typedef struct summary_json_out {
    FILE *fp;                    /* opened (and committed) by the caller */
    const mis_stats *stats;      /* complete when end is called */
} summary_json_out;

/* Bind c to w writing to fp from stats. */
void summary_json_consumer(summary_json_out *w, FILE *fp, const mis_stats *stats,
                           mis_consumer *c);

#endif /* IGI_SIM_SUMMARY_JSON_H */
