/*
 * linearization.c -- the linearization's words (record.h).
 */
#include <string.h>

#include "igi_stream/record.h"

static const struct {
    igi_linearization lin;
    const char *word;
} lin_words[] = {
    {IGI_LIN_LEGACY, "legacy"},
    {IGI_LIN_BEST_ESTIMATE, "best_estimate"},
};

#define N_LIN_WORDS (sizeof lin_words / sizeof lin_words[0])

const char *stream_linearization_name(igi_linearization lin)
{
    size_t i;
    for (i = 0; i < N_LIN_WORDS; i++) {
        if (lin_words[i].lin == lin) {
            return lin_words[i].word;
        }
    }
    return NULL;
}

int stream_linearization_parse(const char *word, igi_linearization *lin)
{
    size_t i;
    if (word == NULL || lin == NULL) {
        return -1;
    }
    for (i = 0; i < N_LIN_WORDS; i++) {
        if (strcmp(lin_words[i].word, word) == 0) {
            *lin = lin_words[i].lin;
            return 0;
        }
    }
    return -1;
}
