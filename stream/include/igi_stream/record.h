/*
 * record.h -- one record of the filter input stream (docs/filter_inputs.md),
 * the unit the reader, the writer, the packer and the conversion to the
 * filter's API exchange.
 *
 * Values are held in double whatever igi_real is: the text and the packed
 * form carry doubles, and the conversion to igi_real happens in one place
 * (convert.h).
 */
#ifndef IGI_STREAM_RECORD_H
#define IGI_STREAM_RECORD_H

#include "igi/filter.h"

/* Format version written in the `stream` record. */
#define STREAM_FORMAT_VERSION 1

/* Design letters of a design record: 'A' .. STREAM_DESIGN_LAST. */
#define STREAM_DESIGN_LAST 'D'

/* Largest sat_id of a pr/prr record (reader and writer agree on 0..this). */
#define STREAM_SAT_ID_MAX 100000

/* Status of the writer, packer and conversion functions. */
typedef enum stream_status {
    STREAM_OK = 0,
    STREAM_ERR_NULL = -1,   /* a NULL argument                              */
    STREAM_ERR_KIND = -2,   /* the record is not of a kind the call accepts */
    STREAM_ERR_SPACE = -3,  /* the output buffer is too small               */
    STREAM_ERR_IO = -4,     /* the FILE refused the bytes                   */
    STREAM_ERR_FORMAT = -5, /* packed bytes that are not the pack format    */
    STREAM_ERR_VALUE = -6   /* a value the reader would refuse (writer)     */
} stream_status;

typedef enum stream_kind {
    STREAM_REC_VERSION = 1, /* stream <version>                             */
    STREAM_REC_DESIGN,      /* design <A|B|C|D> linearization <legacy|best_estimate> */
    STREAM_REC_INIT,        /* INS-indicated state at the start             */
    STREAM_REC_INS,         /* one INS step                                 */
    STREAM_REC_TU,          /* time update                                  */
    STREAM_REC_PR,          /* pseudo-range difference                      */
    STREAM_REC_PRR,         /* pseudo-range-rate difference                 */
    STREAM_REC_BARO         /* baro altitude difference (h_baro - h_INS)    */
} stream_kind;

/* One record.  Fields not used by a kind are zero. */
typedef struct stream_record {
    stream_kind kind;
    long line;                      /* 1-based line number in the source (0: not from text) */
    int version;                    /* VERSION                              */
    char design;                    /* DESIGN: 'A', 'B', 'C' or 'D'         */
    igi_linearization linearization; /* DESIGN                              */
    double t_s;                     /* INIT, INS, TU, PR, PRR, BARO         */
    double dt_s;                    /* INS: step length, s                  */
    double lat_rad, lon_rad, alt_ft;/* INIT, INS: INS-indicated (end of step) */
    double v_enu_fps[3];            /* INIT, INS: east, north, up           */
    double dv_enu_fps[3];           /* INS: integrated specific force, ENU  */
    double wander_rad;              /* INIT, INS                            */
    int sat_id;                     /* PR, PRR                              */
    double sat_ecef_ft[3];          /* PR, PRR                              */
    double sat_vel_ecef_fps[3];     /* PRR                                  */
    double z;                       /* PR: ft; PRR: ft/s (measured - computed);
                                       BARO: ft (baro minus INS altitude)   */
} stream_record;

/*
 * The one table of the linearization's words in the stream, on command lines
 * and in reports: "legacy" <-> IGI_LIN_LEGACY, "best_estimate" <->
 * IGI_LIN_BEST_ESTIMATE.
 *
 * stream_linearization_name: the word, or NULL for a value outside the enum.
 * stream_linearization_parse: 0 and *lin set for one of the two words;
 * -1 (and *lin untouched) for anything else, NULL included.
 */
const char *stream_linearization_name(igi_linearization lin);
int stream_linearization_parse(const char *word, igi_linearization *lin);

#endif /* IGI_STREAM_RECORD_H */
