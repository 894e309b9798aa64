/*
 * rp_report.c -- the out_<tag>.bin header and the target_<tag>.txt summary
 * of one replayed filter (rp_design.h, replay_format.h).
 */
#include <string.h>

#include "replay_platform.h"
#include "rp_design.h"
#include "rp_text.h"

void rp_write_out_header(rp_design *d)
{
    unsigned char h[RP_OUT_HEADER_BYTES];
    const char *plat = rp_platform_name();
    const char *name;
    size_t i, l;
    memset(h, 0, sizeof h);
    memcpy(h, RP_OUT_MAGIC, sizeof RP_OUT_MAGIC);
    rp_put_u32(h + 8, RP_FORMAT_VERSION);
    rp_put_u32(h + 12, (uint32_t)sizeof(igi_real));
    rp_put_u32(h + 16, (uint32_t)d->design);
    rp_put_u32(h + 20, (uint32_t)d->n);
    rp_put_u32(h + 24, (uint32_t)d->cfg.linearization);
    rp_put_u32(h + 28, (uint32_t)RP_OUT_RECORD_BYTES(sizeof(igi_real)));
    rp_put_u32(h + 32, (uint32_t)sizeof(igi_filter));
    rp_put_u32(h + 36, (uint32_t)sizeof(igi_ud_work));
    rp_put_u32(h + 40, (uint32_t)sizeof(igi_filter_config));
    rp_put_u32(h + 44, (uint32_t)sizeof(igi_filter_estimate));
    l = strlen(plat);
    memcpy(h + 48, plat, l < 15u ? l : 15u);
    for (i = 0u; i < d->n && i < RP_OUT_STATES; i++) {
        if (igi_filter_state_name(d->design, i, &name) == IGI_OK) {
            l = strlen(name);
            memcpy(h + 64u + RP_NAME_BYTES * i, name, l < 15u ? l : 15u);
        }
    }
    rp_out_put(&d->out, h, sizeof h);
}

void rp_write_summary(rp_design *d, const char *dir, const char *method,
                      uint32_t n_records)
{
    rp_out *o = &d->counts; /* reuse the buffer: counts are closed by now */
    size_t a;
    if (rp_out_open(o, dir, "target_", d->tag, ".txt") != 0) {
        return;
    }
    rp_text[0] = '\0';
    rp_cat(rp_text, sizeof rp_text, "platform=");
    rp_cat(rp_text, sizeof rp_text, rp_platform_name());
    rp_cat(rp_text, sizeof rp_text, "\n");
    rp_kv(rp_text, sizeof rp_text, "real_bytes", (uint32_t)sizeof(igi_real));
    rp_kv(rp_text, sizeof rp_text, "design", (uint32_t)d->design);
    rp_kv(rp_text, sizeof rp_text, "linearization", (uint32_t)d->cfg.linearization);
    rp_kv(rp_text, sizeof rp_text, "n_states", (uint32_t)d->n);
    rp_kv(rp_text, sizeof rp_text, "sizeof_igi_filter", (uint32_t)sizeof(igi_filter));
    rp_kv(rp_text, sizeof rp_text, "sizeof_igi_ud_work", (uint32_t)sizeof(igi_ud_work));
    rp_kv(rp_text, sizeof rp_text, "sizeof_igi_filter_scratch",
          (uint32_t)sizeof(igi_filter_scratch));
    rp_kv(rp_text, sizeof rp_text, "sizeof_igi_filter_config",
          (uint32_t)sizeof(igi_filter_config));
    rp_kv(rp_text, sizeof rp_text, "sizeof_igi_filter_estimate",
          (uint32_t)sizeof(igi_filter_estimate));
    rp_kv(rp_text, sizeof rp_text, "records", n_records);
    rp_kv(rp_text, sizeof rp_text, "cycles", d->cycle_no);
    rp_kv(rp_text, sizeof rp_text, "call_errors", d->n_errors);
    rp_out_text(o, rp_text);
    rp_out_text(o, method);
    for (a = 0u; a < RP_API_COUNT; a++) {
        rp_text[0] = '\0';
        rp_cat(rp_text, sizeof rp_text, "stack_measured.");
        rp_cat(rp_text, sizeof rp_text, rp_api_name[a]);
        rp_cat(rp_text, sizeof rp_text, "=");
        rp_cat_u32(rp_text, sizeof rp_text, d->stack_max[a]);
        rp_cat(rp_text, sizeof rp_text, d->stack_overflow[a] ? "+\n" : "\n");
        rp_cat(rp_text, sizeof rp_text, "insns_max.");
        rp_cat(rp_text, sizeof rp_text, rp_api_name[a]);
        rp_cat(rp_text, sizeof rp_text, "=");
        rp_cat_u32(rp_text, sizeof rp_text, d->insns_max[a]);
        rp_cat(rp_text, sizeof rp_text, "\n");
        rp_out_text(o, rp_text);
    }
    (void)rp_out_close(o);
}
