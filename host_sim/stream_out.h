/*
 * stream_out.h -- the mission consumer that writes the filter input stream
 * (docs/filter_inputs.md): the header, the init record, then per sample the
 * "ins" record and per cycle "tu", the "pr"/"prr" measurements and (when a
 * design of the run takes it, D) the "baro" measurement, exactly
 * as fed to the filters (igi_real values), through the stream library's
 * writer, which alone formats the stream's text.
 */
#ifndef IGI_SIM_STREAM_OUT_H
#define IGI_SIM_STREAM_OUT_H

#include <stdio.h>

#include "mission_record.h"

typedef struct stream_out {
    FILE *fp;                 /* opened (and committed) by the caller */
} stream_out;

/* Bind c to s writing to fp (which must stay open for the run). */
void stream_out_consumer(stream_out *s, FILE *fp, mis_consumer *c);

#endif /* IGI_SIM_STREAM_OUT_H */
