/*
 * test_stream_pack.c -- the packed stream (igi_stream/pack.h): every kind
 * packs and unpacks to the same bits, the header carries count and hint,
 * and bytes that are not the format are refused.  Memory only: it runs on
 * the target too.
 */
#include <string.h>

#include "igi_stream/pack.h"
#include "unity.h"

void setUp(void) {}
void tearDown(void) {}

static stream_record make(stream_kind kind)
{
    stream_record r;
    memset(&r, 0, sizeof r);
    r.kind = kind;
    r.t_s = 0.1;
    if (kind == STREAM_REC_INIT || kind == STREAM_REC_INS) {
        r.dt_s = (kind == STREAM_REC_INS) ? 0.1 : 0.0;
        r.lat_rad = 0.74205582030625583;
        r.lon_rad = -1.2387892251070942;
        r.alt_ft = 24638.347194000002;
        r.v_enu_fps[0] = 824.0;
        r.v_enu_fps[1] = 5.0000000000000497;
        r.v_enu_fps[2] = -0.1;
        if (kind == STREAM_REC_INS) {
            r.dv_enu_fps[0] = -6.7349925006420983e-19;
            r.dv_enu_fps[1] = 0.010999077456996194;
            r.dv_enu_fps[2] = 3.1973380777517608;
        }
        r.wander_rad = 0.050000000000000003;
    } else if (kind == STREAM_REC_PR || kind == STREAM_REC_PRR) {
        r.sat_id = 24;
        r.sat_ecef_ft[0] = -45511234.125;
        r.sat_ecef_ft[1] = 12345678.5;
        r.sat_ecef_ft[2] = 70000000.25;
        if (kind == STREAM_REC_PRR) {
            r.sat_vel_ecef_fps[0] = 1234.5;
            r.sat_vel_ecef_fps[1] = -8000.25;
            r.sat_vel_ecef_fps[2] = 3000.125;
        }
        r.z = -7.75;
    } else if (kind == STREAM_REC_BARO) {
        r.z = -123.45678901234567;
    }
    return r;
}

/* Field by field (bits of doubles: 0.0 tolerance; struct padding is not
 * compared). */
static void assert_same_record(const stream_record *a, const stream_record *b)
{
    size_t k;
    TEST_ASSERT_EQUAL_INT(a->kind, b->kind);
    TEST_ASSERT_EQUAL_INT(a->sat_id, b->sat_id);
    TEST_ASSERT_EQUAL_MEMORY(&a->t_s, &b->t_s, sizeof a->t_s);
    TEST_ASSERT_EQUAL_MEMORY(&a->dt_s, &b->dt_s, sizeof a->dt_s);
    TEST_ASSERT_EQUAL_MEMORY(&a->lat_rad, &b->lat_rad, sizeof a->lat_rad);
    TEST_ASSERT_EQUAL_MEMORY(&a->lon_rad, &b->lon_rad, sizeof a->lon_rad);
    TEST_ASSERT_EQUAL_MEMORY(&a->alt_ft, &b->alt_ft, sizeof a->alt_ft);
    TEST_ASSERT_EQUAL_MEMORY(&a->wander_rad, &b->wander_rad, sizeof a->wander_rad);
    TEST_ASSERT_EQUAL_MEMORY(&a->z, &b->z, sizeof a->z);
    for (k = 0; k < 3u; k++) {
        TEST_ASSERT_EQUAL_MEMORY(&a->v_enu_fps[k], &b->v_enu_fps[k], sizeof(double));
        TEST_ASSERT_EQUAL_MEMORY(&a->dv_enu_fps[k], &b->dv_enu_fps[k], sizeof(double));
        TEST_ASSERT_EQUAL_MEMORY(&a->sat_ecef_ft[k], &b->sat_ecef_ft[k], sizeof(double));
        TEST_ASSERT_EQUAL_MEMORY(&a->sat_vel_ecef_fps[k], &b->sat_vel_ecef_fps[k],
                                 sizeof(double));
    }
}

static void test_every_kind_unpacks_to_the_record_it_packed(void)
{
    static const stream_kind kinds[6] = {STREAM_REC_INIT, STREAM_REC_INS, STREAM_REC_TU,
                                         STREAM_REC_PR, STREAM_REC_PRR, STREAM_REC_BARO};
    unsigned char b[STREAM_PACK_RECORD_BYTES];
    size_t i;
    for (i = 0; i < 6u; i++) {
        stream_record in = make(kinds[i]), out;
        TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_pack_record(&in, b));
        TEST_ASSERT_EQUAL_INT((int)i + 1, (int)b[0]);     /* STREAM_PACK_INIT.. */
        TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_unpack_record(b, &out));
        assert_same_record(&in, &out);
    }
}

static void test_packed_bytes_are_little_endian_ieee(void)
{
    stream_record r = make(STREAM_REC_TU);
    unsigned char b[STREAM_PACK_RECORD_BYTES];
    /* 0.1 = 0x3FB999999999999A */
    static const unsigned char t01[8] = {0x9A, 0x99, 0x99, 0x99, 0x99, 0x99, 0xB9, 0x3F};
    r.t_s = 0.1;
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_pack_record(&r, b));
    TEST_ASSERT_EQUAL_MEMORY(t01, b + 8, 8u);
    TEST_ASSERT_EQUAL_INT(3, (int)b[0]);
    TEST_ASSERT_EQUAL_INT(0, (int)(b[1] | b[2] | b[3] | b[4]));
}

static void test_header_carries_count_and_hint(void)
{
    unsigned char b[STREAM_PACK_HEADER_BYTES];
    stream_pack_header h, g;
    memset(&h, 0, sizeof h);
    h.n_records = 70123u;
    h.design = 'B';
    h.linearization = IGI_LIN_LEGACY;
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_pack_header_write(&h, b));
    TEST_ASSERT_EQUAL_MEMORY("IGIRPK1", b, 8u);
    TEST_ASSERT_EQUAL_INT('B', (int)b[28]);
    TEST_ASSERT_EQUAL_INT(1, (int)b[29]);
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_pack_header_read(b, &g));
    TEST_ASSERT_EQUAL_UINT(70123u, g.n_records);
    TEST_ASSERT_EQUAL_INT('B', g.design);
    TEST_ASSERT_EQUAL_INT(IGI_LIN_LEGACY, g.linearization);
}

static void test_bytes_that_are_not_the_format_are_refused(void)
{
    unsigned char b[STREAM_PACK_HEADER_BYTES], c[STREAM_PACK_HEADER_BYTES];
    unsigned char r[STREAM_PACK_RECORD_BYTES];
    stream_pack_header h;
    stream_record rec = make(STREAM_REC_VERSION);
    memset(&h, 0, sizeof h);
    TEST_ASSERT_EQUAL_INT(STREAM_OK, stream_pack_header_write(&h, b));
    memcpy(c, b, sizeof c);
    c[0] = 'X';                                   /* magic */
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_FORMAT, stream_pack_header_read(c, &h));
    memcpy(c, b, sizeof c);
    c[8] = 2u;                                    /* version */
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_FORMAT, stream_pack_header_read(c, &h));
    memcpy(c, b, sizeof c);
    c[12] = 0u;                                   /* record size */
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_FORMAT, stream_pack_header_read(c, &h));
    memcpy(c, b, sizeof c);
    c[23] ^= 0x80u;                               /* probe: -1.5 */
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_FORMAT, stream_pack_header_read(c, &h));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_KIND, stream_pack_record(&rec, r));
    rec.kind = STREAM_REC_DESIGN;
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_KIND, stream_pack_record(&rec, r));
    memset(r, 0, sizeof r);                       /* kind 0 */
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_FORMAT, stream_unpack_record(r, &rec));
    r[0] = 7u;                                    /* past STREAM_PACK_BARO */
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_FORMAT, stream_unpack_record(r, &rec));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_unpack_record(NULL, &rec));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_unpack_record(r, NULL));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_pack_record(NULL, r));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_pack_record(&rec, NULL));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_pack_header_write(NULL, b));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_pack_header_write(&h, NULL));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_pack_header_read(NULL, &h));
    TEST_ASSERT_EQUAL_INT(STREAM_ERR_NULL, stream_pack_header_read(b, NULL));
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_every_kind_unpacks_to_the_record_it_packed);
    RUN_TEST(test_packed_bytes_are_little_endian_ieee);
    RUN_TEST(test_header_carries_count_and_hint);
    RUN_TEST(test_bytes_that_are_not_the_format_are_refused);
    return UNITY_END();
}
