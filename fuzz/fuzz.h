/*
 * fuzz.h -- the libFuzzer entry point every harness in fuzz/ defines, and
 * the check that stops a run on a broken property (docs/verification.md).
 * The same harness source links either with libFuzzer (clang
 * -fsanitize=fuzzer, the IGI_FUZZ build) or with replay_main.c, which feeds
 * it the files of a corpus (the CTest regression replay, any compiler).
 */
#ifndef IGI_FUZZ_H
#define IGI_FUZZ_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* A property does not hold: say which and where, then abort (libFuzzer
 * saves the input as a crash; the replay fails). */
#define FUZZ_CHECK(cond, what)                                                      \
    do {                                                                            \
        if (!(cond)) {                                                              \
            (void)fprintf(stderr, "%s:%d: property broken: %s (%s)\n", __FILE__,     \
                          __LINE__, (what), #cond);                                 \
            abort();                                                                \
        }                                                                           \
    } while (0)

#endif /* IGI_FUZZ_H */
