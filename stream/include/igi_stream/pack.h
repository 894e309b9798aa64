/*
 * pack.h -- the packed (binary) form of the filter input stream, read by the
 * replay harness on the host and on the bare-metal target, so that no
 * decimal conversion (glibc's or newlib's strtod) runs on the target and both
 * start from the very same bits.  Little-endian, IEEE-754 doubles.
 *
 *   header  STREAM_PACK_HEADER_BYTES:
 *     0  char[8]  "IGIRPK1\0"
 *     8  u32      STREAM_PACK_VERSION
 *    12  u32      STREAM_PACK_RECORD_BYTES
 *    16  f64      1.5 (byte order / format probe)
 *    24  u32      record count
 *    28  u8       design hint ('A', 'B', 'C', 'D' or 0)
 *    29  u8       linearization hint (igi_linearization: 1 legacy,
 *                 2 best_estimate; 0 none)
 *    30  u8[2]    zero
 *   records STREAM_PACK_RECORD_BYTES each (init, ins, tu, pr, prr, baro; the
 *   version and design records go to the header):
 *     0  u32      kind (STREAM_PACK_*)
 *     4  i32      sat_id (pr, prr; else 0)
 *     8  f64[12]  fields in the text record's order (unused: 0):
 *          init: t lat lon alt ve vn vu wander
 *          ins:  t dt lat lon alt ve vn vu dve dvn dvu wander
 *          tu:   t
 *          pr:   t sx sy sz z
 *          prr:  t sx sy sz svx svy svz z
 *          baro: t z
 *
 * No allocation and no I/O: the target replay links it.
 */
#ifndef IGI_STREAM_PACK_H
#define IGI_STREAM_PACK_H

#include <stdint.h>

#include "igi_stream/record.h"

#define STREAM_PACK_MAGIC "IGIRPK1"
#define STREAM_PACK_VERSION 1u
#define STREAM_PACK_HEADER_BYTES 32u
#define STREAM_PACK_FIELDS 12u
#define STREAM_PACK_RECORD_BYTES (8u + 8u * STREAM_PACK_FIELDS)

/* Record kinds of the packed form. */
enum stream_pack_kind {
    STREAM_PACK_INIT = 1,
    STREAM_PACK_INS = 2,
    STREAM_PACK_TU = 3,
    STREAM_PACK_PR = 4,
    STREAM_PACK_PRR = 5,
    STREAM_PACK_BARO = 6
};

/* What the header says. */
typedef struct stream_pack_header {
    uint32_t n_records;
    char design;                   /* 'A'..'D' or 0: no design record        */
    igi_linearization linearization; /* with design; else 0                 */
} stream_pack_header;

/* Header bytes for h.  STREAM_OK, STREAM_ERR_NULL. */
stream_status stream_pack_header_write(const stream_pack_header *h,
                                       unsigned char out[STREAM_PACK_HEADER_BYTES]);

/* Check magic, version, record size and probe and read the rest.
 * STREAM_OK, STREAM_ERR_NULL, STREAM_ERR_FORMAT. */
stream_status stream_pack_header_read(const unsigned char in[STREAM_PACK_HEADER_BYTES],
                                      stream_pack_header *h);

/* Record bytes for an init, ins, tu, pr, prr or baro record.  STREAM_OK,
 * STREAM_ERR_NULL, STREAM_ERR_KIND (version, design or unknown). */
stream_status stream_pack_record(const stream_record *rec,
                                 unsigned char out[STREAM_PACK_RECORD_BYTES]);

/* The record of packed bytes (rec->line = 0).  STREAM_OK, STREAM_ERR_NULL,
 * STREAM_ERR_FORMAT (an unknown kind). */
stream_status stream_unpack_record(const unsigned char in[STREAM_PACK_RECORD_BYTES],
                                   stream_record *rec);

#endif /* IGI_STREAM_PACK_H */
