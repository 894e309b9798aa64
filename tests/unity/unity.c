/*
 * unity.c -- igi's in-tree implementation of the Unity API subset declared in
 * unity.h (written for igi, not copied from ThrowTheSwitch Unity).
 *
 * All output goes through UNITY_OUTPUT_CHAR so that the bare-metal target can
 * route it to semihosting.  Numbers are formatted here (integers) or with
 * snprintf (floating point, %.9g / %.17g) into a local buffer.
 */
#include "unity.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#ifndef UNITY_OUTPUT_CHAR
#define UNITY_OUTPUT_CHAR(a) (void)putchar(a)
#else
#ifdef UNITY_OUTPUT_CHAR_HEADER_DECLARATION
extern void UNITY_OUTPUT_CHAR_HEADER_DECLARATION;
#endif
#endif
#ifndef UNITY_OUTPUT_FLUSH
#define UNITY_OUTPUT_FLUSH() (void)fflush(stdout)
#else
#ifdef UNITY_OUTPUT_FLUSH_HEADER_DECLARATION
extern void UNITY_OUTPUT_FLUSH_HEADER_DECLARATION;
#endif
#endif

struct UNITY_STORAGE_T Unity;

/* ---- Low-level printing ------------------------------------------------ */

static void unity_print(const char *s)
{
    if (s == NULL) {
        s = "(null)";
    }
    while (*s != '\0') {
        UNITY_OUTPUT_CHAR((int)(unsigned char)*s);
        s++;
    }
}

static void unity_eol(void)
{
    UNITY_OUTPUT_CHAR('\n');
    UNITY_OUTPUT_FLUSH();
}

static void unity_print_uint(UNITY_UINT v)
{
    char buf[24];
    size_t i = 0;
    do {
        buf[i++] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v != 0u && i < sizeof buf);
    while (i > 0u) {
        i--;
        UNITY_OUTPUT_CHAR((int)buf[i]);
    }
}

static void unity_print_int(UNITY_INT v)
{
    if (v < 0) {
        UNITY_OUTPUT_CHAR('-');
        /* Negate in unsigned arithmetic so that LLONG_MIN prints correctly. */
        unity_print_uint(0u - (UNITY_UINT)v);
    } else {
        unity_print_uint((UNITY_UINT)v);
    }
}

static void unity_print_hex8(unsigned int v)
{
    static const char digits[] = "0123456789ABCDEF";
    unity_print("0x");
    UNITY_OUTPUT_CHAR((int)digits[(v >> 4) & 0xFu]);
    UNITY_OUTPUT_CHAR((int)digits[v & 0xFu]);
}

static void unity_print_double(UNITY_DOUBLE v, int significant)
{
    char buf[40];
    (void)snprintf(buf, sizeof buf, "%.*g", significant, v);
    unity_print(buf);
}

/* ---- Result lines ------------------------------------------------------ */

static void unity_result_begin(UNITY_LINE_TYPE line)
{
    unity_print(Unity.TestFile);
    UNITY_OUTPUT_CHAR(':');
    unity_print_uint((UNITY_UINT)line);
    UNITY_OUTPUT_CHAR(':');
    unity_print(Unity.CurrentTestName);
    UNITY_OUTPUT_CHAR(':');
}

static void unity_fail_begin(UNITY_LINE_TYPE line)
{
    unity_result_begin(line);
    unity_print("FAIL:");
}

static void unity_add_message(const char *message)
{
    if (message != NULL) {
        unity_print(". ");
        unity_print(message);
    }
}

static void unity_bail(void)
{
    unity_eol();
    Unity.CurrentTestFailed = 1;
    longjmp(Unity.AbortFrame, 1);
}

/* ---- Runner ------------------------------------------------------------ */

void UnityBegin(const char *filename)
{
    Unity.TestFile = filename;
    Unity.CurrentTestName = NULL;
    Unity.CurrentTestLineNumber = 0;
    Unity.NumberOfTests = 0;
    Unity.TestFailures = 0;
    Unity.TestIgnores = 0;
    Unity.CurrentTestFailed = 0;
    Unity.CurrentTestIgnored = 0;
}

static void unity_conclude_test(void)
{
    if (Unity.CurrentTestIgnored) {
        Unity.TestIgnores++;
    } else if (!Unity.CurrentTestFailed) {
        unity_result_begin(Unity.CurrentTestLineNumber);
        unity_print("PASS");
        unity_eol();
    } else {
        Unity.TestFailures++;
    }
    Unity.CurrentTestFailed = 0;
    Unity.CurrentTestIgnored = 0;
}

void UnityDefaultTestRun(UnityTestFunction func, const char *name, int line)
{
    Unity.CurrentTestName = name;
    Unity.CurrentTestLineNumber = (UNITY_LINE_TYPE)line;
    Unity.NumberOfTests++;
    if (TEST_PROTECT()) {
        setUp();
        func();
    }
    /* As in Unity, tearDown runs after a failure or an ignore too. */
    if (TEST_PROTECT()) {
        tearDown();
    }
    unity_conclude_test();
}

int UnityEnd(void)
{
    unity_eol();
    unity_print("-----------------------");
    unity_eol();
    unity_print_uint((UNITY_UINT)Unity.NumberOfTests);
    unity_print(" Tests ");
    unity_print_uint((UNITY_UINT)Unity.TestFailures);
    unity_print(" Failures ");
    unity_print_uint((UNITY_UINT)Unity.TestIgnores);
    unity_print(" Ignored ");
    unity_eol();
    unity_print(Unity.TestFailures == 0u ? "OK" : "FAIL");
    unity_eol();
    return (int)Unity.TestFailures;
}

/* ---- Control ----------------------------------------------------------- */

void UnityFail(const char *message, UNITY_LINE_TYPE line)
{
    unity_result_begin(line);
    unity_print("FAIL");
    if (message != NULL) {
        /* As Unity: ':' then the message, with one space between. */
        UNITY_OUTPUT_CHAR(':');
        if (message[0] != ' ') {
            UNITY_OUTPUT_CHAR(' ');
        }
        unity_print(message);
    }
    unity_bail();
}

void UnityIgnore(const char *message, UNITY_LINE_TYPE line)
{
    unity_result_begin(line);
    unity_print("IGNORE");
    if (message != NULL) {
        unity_print(": ");
        unity_print(message);
    }
    unity_eol();
    Unity.CurrentTestIgnored = 1;
    longjmp(Unity.AbortFrame, 1);
}

void UnityMessage(const char *message, UNITY_LINE_TYPE line)
{
    unity_result_begin(line);
    unity_print("INFO");
    if (message != NULL) {
        unity_print(": ");
        unity_print(message);
    }
    unity_eol();
}

/* ---- Assertions -------------------------------------------------------- */

void UnityAssertTrue(int condition, const char *message, UNITY_LINE_TYPE line)
{
    if (!condition) {
        UnityFail(message, line);
    }
}

void UnityAssertEqualInt(UNITY_INT expected, UNITY_INT actual,
                         const char *message, UNITY_LINE_TYPE line)
{
    if (expected == actual) {
        return;
    }
    unity_fail_begin(line);
    unity_print(" Expected ");
    unity_print_int(expected);
    unity_print(" Was ");
    unity_print_int(actual);
    unity_add_message(message);
    unity_bail();
}

void UnityAssertEqualUint(UNITY_UINT expected, UNITY_UINT actual,
                          const char *message, UNITY_LINE_TYPE line)
{
    if (expected == actual) {
        return;
    }
    unity_fail_begin(line);
    unity_print(" Expected ");
    unity_print_uint(expected);
    unity_print(" Was ");
    unity_print_uint(actual);
    unity_add_message(message);
    unity_bail();
}

void UnityAssertNull(const void *pointer, int want_null, const char *message,
                     UNITY_LINE_TYPE line)
{
    if ((pointer == NULL) == (want_null != 0)) {
        return;
    }
    if (message == NULL) {
        message = want_null ? " Expected NULL" : " Expected Non-NULL";
    }
    UnityFail(message, line);
}

static void unity_print_quoted(const char *s)
{
    if (s == NULL) {
        unity_print("NULL");
        return;
    }
    UNITY_OUTPUT_CHAR('\'');
    unity_print(s);
    UNITY_OUTPUT_CHAR('\'');
}

void UnityAssertEqualString(const char *expected, const char *actual,
                            const char *message, UNITY_LINE_TYPE line)
{
    if (expected == NULL && actual == NULL) {
        return;
    }
    if (expected != NULL && actual != NULL && strcmp(expected, actual) == 0) {
        return;
    }
    unity_fail_begin(line);
    unity_print(" Expected ");
    unity_print_quoted(expected);
    unity_print(" Was ");
    unity_print_quoted(actual);
    unity_add_message(message);
    unity_bail();
}

void UnityAssertEqualMemory(const void *expected, const void *actual,
                            size_t length, const char *message,
                            UNITY_LINE_TYPE line)
{
    const unsigned char *e = (const unsigned char *)expected;
    const unsigned char *a = (const unsigned char *)actual;
    size_t i;

    if (length == 0u) {
        unity_fail_begin(line);
        unity_print(" You Asked Me To Compare Nothing, Which Was Pointless.");
        unity_add_message(message);
        unity_bail();
    }
    if (e == a) {
        return;
    }
    if (e == NULL || a == NULL) {
        unity_fail_begin(line);
        unity_print(e == NULL ? " Expected pointer to be NULL"
                              : " Actual pointer was NULL");
        unity_add_message(message);
        unity_bail();
    }
    for (i = 0; i < length; i++) {
        if (e[i] != a[i]) {
            unity_fail_begin(line);
            unity_print(" Memory Mismatch. Byte ");
            unity_print_uint((UNITY_UINT)i);
            unity_print(" Expected ");
            unity_print_hex8(e[i]);
            unity_print(" Was ");
            unity_print_hex8(a[i]);
            unity_add_message(message);
            unity_bail();
        }
    }
}

static void unity_fail_within(UNITY_DOUBLE expected, UNITY_DOUBLE actual,
                              int significant, const char *message,
                              UNITY_LINE_TYPE line)
{
    unity_fail_begin(line);
    unity_print(" Expected ");
    unity_print_double(expected, significant);
    unity_print(" Was ");
    unity_print_double(actual, significant);
    unity_add_message(message);
    unity_bail();
}

static void unity_fail_order(UNITY_DOUBLE threshold, UNITY_DOUBLE actual,
                             int want_greater, int significant,
                             const char *message, UNITY_LINE_TYPE line)
{
    unity_fail_begin(line);
    unity_print(" Expected ");
    unity_print_double(actual, significant);
    unity_print(want_greater ? " to be greater than " : " to be less than ");
    unity_print_double(threshold, significant);
    unity_add_message(message);
    unity_bail();
}

void UnityAssertFloatsWithin(UNITY_FLOAT delta, UNITY_FLOAT expected,
                             UNITY_FLOAT actual, const char *message,
                             UNITY_LINE_TYPE line)
{
    /* Unity's rule: equal infinities pass, NaN vs NaN passes, otherwise the
     * absolute difference (in float, as Unity) must be finite and <= |delta|. */
    UNITY_FLOAT diff;
    int ok;
    if (isinf(expected) && isinf(actual) && ((expected < 0) == (actual < 0))) {
        ok = 1;
    } else if (isnan(expected) && isnan(actual)) {
        ok = 1;
    } else {
        diff = actual - expected;
        if (diff < 0) {
            diff = -diff;
        }
        if (delta < 0) {
            delta = -delta;
        }
        ok = !(isnan(diff) || isinf(diff) || diff > delta);
    }
    if (!ok) {
        unity_fail_within((UNITY_DOUBLE)expected, (UNITY_DOUBLE)actual, 9,
                          message, line);
    }
}

void UnityAssertFloatOrder(UNITY_FLOAT threshold, UNITY_FLOAT actual,
                           int want_greater, const char *message,
                           UNITY_LINE_TYPE line)
{
    int ok = want_greater ? (actual > threshold) : (actual < threshold);
    if (!ok) {
        unity_fail_order((UNITY_DOUBLE)threshold, (UNITY_DOUBLE)actual,
                         want_greater, 9, message, line);
    }
}

#ifdef UNITY_INCLUDE_DOUBLE
/* Unity's rule: equal infinities pass, NaN vs NaN passes, otherwise the
 * absolute difference must be finite and not exceed |delta|. */
static int unity_doubles_within(UNITY_DOUBLE delta, UNITY_DOUBLE expected,
                                UNITY_DOUBLE actual)
{
    UNITY_DOUBLE diff;
    if (isinf(expected) && isinf(actual) && ((expected < 0) == (actual < 0))) {
        return 1;
    }
    if (isnan(expected) && isnan(actual)) {
        return 1;
    }
    diff = actual - expected;
    if (diff < 0) {
        diff = -diff;
    }
    if (delta < 0) {
        delta = -delta;
    }
    return !(isnan(diff) || isinf(diff) || diff > delta);
}

void UnityAssertDoublesWithin(UNITY_DOUBLE delta, UNITY_DOUBLE expected,
                              UNITY_DOUBLE actual, const char *message,
                              UNITY_LINE_TYPE line)
{
    if (!unity_doubles_within(delta, expected, actual)) {
        unity_fail_within(expected, actual, 17, message, line);
    }
}

void UnityAssertDoubleOrder(UNITY_DOUBLE threshold, UNITY_DOUBLE actual,
                            int want_greater, const char *message,
                            UNITY_LINE_TYPE line)
{
    int ok = want_greater ? (actual > threshold) : (actual < threshold);
    if (!ok) {
        unity_fail_order(threshold, actual, want_greater, 17, message, line);
    }
}
#endif
