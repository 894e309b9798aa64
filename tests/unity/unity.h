/*
 * unity.h -- igi's in-tree implementation of a SUBSET of the API of the
 * ThrowTheSwitch Unity test framework (https://github.com/ThrowTheSwitch/Unity).
 *
 * This file and unity.c were written for igi; no Unity code was copied.  They
 * reproduce the documented behaviour of the macros below so that the tests
 * build unchanged against a real Unity (configure with -DUNITY_ROOT=<Unity
 * tree>, or have find_package(unity CONFIG) find an installed unity::framework;
 * see README.md).  Anything not listed here is NOT provided.
 *
 * The subset:
 *   Runner      setUp(), tearDown() (defined by each test file), UNITY_BEGIN(),
 *               RUN_TEST(fn), UNITY_END() (returns the failure count),
 *               TEST_PROTECT(), TEST_ABORT().
 *   Plain       TEST_ASSERT(c), TEST_ASSERT_TRUE(c), TEST_ASSERT_FALSE(c),
 *               TEST_ASSERT_NULL(p), TEST_ASSERT_NOT_NULL(p)
 *   Integers    TEST_ASSERT_EQUAL(e, a), TEST_ASSERT_EQUAL_INT(e, a),
 *               TEST_ASSERT_EQUAL_UINT(e, a), TEST_ASSERT_EQUAL_UINT32(e, a)
 *   Strings     TEST_ASSERT_EQUAL_STRING(e, a)
 *   Memory      TEST_ASSERT_EQUAL_MEMORY(e, a, len)
 *   Float       TEST_ASSERT_FLOAT_WITHIN(delta, e, a), TEST_ASSERT_EQUAL_FLOAT(e, a),
 *               TEST_ASSERT_LESS_THAN_FLOAT(threshold, a),
 *               TEST_ASSERT_GREATER_THAN_FLOAT(threshold, a)
 *   Double      the same four with _DOUBLE (only with UNITY_INCLUDE_DOUBLE)
 *   Control     TEST_FAIL(), TEST_FAIL_MESSAGE(m), TEST_IGNORE(),
 *               TEST_IGNORE_MESSAGE(m), TEST_MESSAGE(m)
 *   and a _MESSAGE(..., m) variant of every assertion above.
 *
 * Semantics mirrored from Unity:
 *   - A failing assertion prints "file:line:test:FAIL: detail. message" (for
 *     the boolean and pointer asserts the message replaces the detail) and
 *     longjmps out of the test (the rest of the test does not run); tearDown()
 *     still runs.  A passing test prints "file:line:test:PASS"; an ignored one
 *     "file:line:test:IGNORE[: message]".  "file" is the file that called
 *     UNITY_BEGIN(); "line" is the assertion's line (the test's line for PASS).
 *   - UNITY_END() prints "-----------------------", then
 *     "N Tests M Failures K Ignored", then "OK" or "FAIL", and returns M, so
 *     `return UNITY_END();` from main gives a non-zero exit status on failure.
 *   - TEST_ASSERT_EQUAL_FLOAT/DOUBLE compare relatively: they pass when
 *     |a - e| <= |e| * UNITY_FLOAT_PRECISION (0.00001f) or
 *     |e| * UNITY_DOUBLE_PRECISION (1e-12); an expected 0 is therefore exact.
 *     The _WITHIN forms use |delta|.  Equal infinities and NaN vs NaN compare
 *     equal (Unity's default, UNITY_NAN_NOT_EQUAL_NAN undefined); any other
 *     NaN or infinite difference fails.
 *   - Double assertions exist only when UNITY_INCLUDE_DOUBLE is defined (as in
 *     Unity, where they are off by default).  Without it each one fails at run
 *     time with "Unity Double Precision Disabled".  igi's CMake defines
 *     UNITY_INCLUDE_DOUBLE for every test and for unity.c.
 *   - Output goes character by character through UNITY_OUTPUT_CHAR(c)
 *     (default putchar); define UNITY_OUTPUT_CHAR(a) and
 *     UNITY_OUTPUT_CHAR_HEADER_DECLARATION (e.g. igi_target_putchar(int)) to
 *     redirect it, and UNITY_OUTPUT_FLUSH() to flush at the end of a line.
 *     The bare-metal target does so in its unity_config.h (included when
 *     UNITY_INCLUDE_CONFIG_H is defined, as in Unity) to print through
 *     semihosting.
 *   - Integers are compared as long long / unsigned long long.
 */
#ifndef IGI_UNITY_SUBSET_H
#define IGI_UNITY_SUBSET_H

/* As in Unity: -DUNITY_INCLUDE_CONFIG_H pulls in the user's unity_config.h
 * (the cross build uses firmware/target/unity_config.h for its output). */
#ifdef UNITY_INCLUDE_CONFIG_H
#include "unity_config.h"
#endif

#include <setjmp.h>
#include <stddef.h>
#include <stdint.h>

#define UNITY_VERSION_IGI_SUBSET 1

#ifndef UNITY_FLOAT_PRECISION
#define UNITY_FLOAT_PRECISION (0.00001f)
#endif
#ifndef UNITY_DOUBLE_PRECISION
#define UNITY_DOUBLE_PRECISION (1e-12)
#endif

typedef long long UNITY_INT;
typedef unsigned long long UNITY_UINT;
typedef float UNITY_FLOAT;
typedef double UNITY_DOUBLE;
typedef unsigned long UNITY_LINE_TYPE;

/* Defined by every test file. */
void setUp(void);
void tearDown(void);

typedef void (*UnityTestFunction)(void);

/* Runner state (names follow Unity's, so that white-box helpers port). */
struct UNITY_STORAGE_T {
    const char *TestFile;
    const char *CurrentTestName;
    UNITY_LINE_TYPE CurrentTestLineNumber;
    unsigned long NumberOfTests;
    unsigned long TestFailures;
    unsigned long TestIgnores;
    int CurrentTestFailed;
    int CurrentTestIgnored;
    jmp_buf AbortFrame;
};
extern struct UNITY_STORAGE_T Unity;

void UnityBegin(const char *filename);
int UnityEnd(void);
void UnityDefaultTestRun(UnityTestFunction func, const char *name, int line);

/* Assertion back ends (not called directly by tests). */
void UnityFail(const char *message, UNITY_LINE_TYPE line);
void UnityIgnore(const char *message, UNITY_LINE_TYPE line);
void UnityMessage(const char *message, UNITY_LINE_TYPE line);
void UnityAssertTrue(int condition, const char *message, UNITY_LINE_TYPE line);
void UnityAssertEqualInt(UNITY_INT expected, UNITY_INT actual,
                         const char *message, UNITY_LINE_TYPE line);
void UnityAssertEqualUint(UNITY_UINT expected, UNITY_UINT actual,
                          const char *message, UNITY_LINE_TYPE line);
void UnityAssertNull(const void *pointer, int want_null, const char *message,
                     UNITY_LINE_TYPE line);
void UnityAssertEqualString(const char *expected, const char *actual,
                            const char *message, UNITY_LINE_TYPE line);
void UnityAssertEqualMemory(const void *expected, const void *actual,
                            size_t length, const char *message,
                            UNITY_LINE_TYPE line);
void UnityAssertFloatsWithin(UNITY_FLOAT delta, UNITY_FLOAT expected,
                             UNITY_FLOAT actual, const char *message,
                             UNITY_LINE_TYPE line);
void UnityAssertFloatOrder(UNITY_FLOAT threshold, UNITY_FLOAT actual,
                           int want_greater, const char *message,
                           UNITY_LINE_TYPE line);
#ifdef UNITY_INCLUDE_DOUBLE
void UnityAssertDoublesWithin(UNITY_DOUBLE delta, UNITY_DOUBLE expected,
                              UNITY_DOUBLE actual, const char *message,
                              UNITY_LINE_TYPE line);
void UnityAssertDoubleOrder(UNITY_DOUBLE threshold, UNITY_DOUBLE actual,
                            int want_greater, const char *message,
                            UNITY_LINE_TYPE line);
#endif

/* ---- Runner ------------------------------------------------------------ */
#define UNITY_BEGIN() UnityBegin(__FILE__)
#define UNITY_END() UnityEnd()
#define RUN_TEST(func) UnityDefaultTestRun((func), #func, __LINE__)
#define TEST_PROTECT() (setjmp(Unity.AbortFrame) == 0)
#define TEST_ABORT() longjmp(Unity.AbortFrame, 1)

#define UNITY_LINE_ ((UNITY_LINE_TYPE)__LINE__)

/* ---- Control ----------------------------------------------------------- */
#define TEST_FAIL_MESSAGE(message) UnityFail((message), UNITY_LINE_)
#define TEST_FAIL() UnityFail(NULL, UNITY_LINE_)
#define TEST_IGNORE_MESSAGE(message) UnityIgnore((message), UNITY_LINE_)
#define TEST_IGNORE() UnityIgnore(NULL, UNITY_LINE_)
#define TEST_MESSAGE(message) UnityMessage((message), UNITY_LINE_)

/* ---- Booleans and pointers --------------------------------------------- */
/* As in Unity, a _MESSAGE variant prints the message instead of the detail. */
#define TEST_ASSERT_MESSAGE(condition, message) \
    UnityAssertTrue((condition) ? 1 : 0, (message), UNITY_LINE_)
#define TEST_ASSERT(condition) \
    TEST_ASSERT_MESSAGE(condition, " Expression Evaluated To FALSE")
#define TEST_ASSERT_TRUE_MESSAGE(condition, message) \
    UnityAssertTrue((condition) ? 1 : 0, (message), UNITY_LINE_)
#define TEST_ASSERT_TRUE(condition) \
    TEST_ASSERT_TRUE_MESSAGE(condition, " Expected TRUE Was FALSE")
#define TEST_ASSERT_FALSE_MESSAGE(condition, message) \
    UnityAssertTrue((condition) ? 0 : 1, (message), UNITY_LINE_)
#define TEST_ASSERT_FALSE(condition) \
    TEST_ASSERT_FALSE_MESSAGE(condition, " Expected FALSE Was TRUE")
#define TEST_ASSERT_NULL_MESSAGE(pointer, message) \
    UnityAssertNull((const void *)(pointer), 1, (message), UNITY_LINE_)
#define TEST_ASSERT_NULL(pointer) TEST_ASSERT_NULL_MESSAGE(pointer, NULL)
#define TEST_ASSERT_NOT_NULL_MESSAGE(pointer, message) \
    UnityAssertNull((const void *)(pointer), 0, (message), UNITY_LINE_)
#define TEST_ASSERT_NOT_NULL(pointer) TEST_ASSERT_NOT_NULL_MESSAGE(pointer, NULL)

/* ---- Integers ---------------------------------------------------------- */
#define TEST_ASSERT_EQUAL_INT_MESSAGE(expected, actual, message) \
    UnityAssertEqualInt((UNITY_INT)(expected), (UNITY_INT)(actual), (message), UNITY_LINE_)
#define TEST_ASSERT_EQUAL_INT(expected, actual) \
    TEST_ASSERT_EQUAL_INT_MESSAGE(expected, actual, NULL)
#define TEST_ASSERT_EQUAL_MESSAGE(expected, actual, message) \
    TEST_ASSERT_EQUAL_INT_MESSAGE(expected, actual, message)
#define TEST_ASSERT_EQUAL(expected, actual) TEST_ASSERT_EQUAL_INT(expected, actual)
#define TEST_ASSERT_EQUAL_UINT_MESSAGE(expected, actual, message) \
    UnityAssertEqualUint((UNITY_UINT)(expected), (UNITY_UINT)(actual), (message), UNITY_LINE_)
#define TEST_ASSERT_EQUAL_UINT(expected, actual) \
    TEST_ASSERT_EQUAL_UINT_MESSAGE(expected, actual, NULL)
/* Unity compares the 32-bit values; both are converted to uint32_t first. */
#define TEST_ASSERT_EQUAL_UINT32_MESSAGE(expected, actual, message) \
    TEST_ASSERT_EQUAL_UINT_MESSAGE((uint32_t)(expected), (uint32_t)(actual), message)
#define TEST_ASSERT_EQUAL_UINT32(expected, actual) \
    TEST_ASSERT_EQUAL_UINT32_MESSAGE(expected, actual, NULL)

/* ---- Strings and memory ------------------------------------------------ */
#define TEST_ASSERT_EQUAL_STRING_MESSAGE(expected, actual, message) \
    UnityAssertEqualString((expected), (actual), (message), UNITY_LINE_)
#define TEST_ASSERT_EQUAL_STRING(expected, actual) \
    TEST_ASSERT_EQUAL_STRING_MESSAGE(expected, actual, NULL)
#define TEST_ASSERT_EQUAL_MEMORY_MESSAGE(expected, actual, len, message) \
    UnityAssertEqualMemory((const void *)(expected), (const void *)(actual), \
                           (size_t)(len), (message), UNITY_LINE_)
#define TEST_ASSERT_EQUAL_MEMORY(expected, actual, len) \
    TEST_ASSERT_EQUAL_MEMORY_MESSAGE(expected, actual, len, NULL)

/* ---- Float ------------------------------------------------------------- */
#define TEST_ASSERT_FLOAT_WITHIN_MESSAGE(delta, expected, actual, message) \
    UnityAssertFloatsWithin((UNITY_FLOAT)(delta), (UNITY_FLOAT)(expected), \
                            (UNITY_FLOAT)(actual), (message), UNITY_LINE_)
#define TEST_ASSERT_FLOAT_WITHIN(delta, expected, actual) \
    TEST_ASSERT_FLOAT_WITHIN_MESSAGE(delta, expected, actual, NULL)
#define TEST_ASSERT_EQUAL_FLOAT_MESSAGE(expected, actual, message) \
    UnityAssertFloatsWithin((UNITY_FLOAT)(expected) * UNITY_FLOAT_PRECISION, \
                            (UNITY_FLOAT)(expected), (UNITY_FLOAT)(actual), \
                            (message), UNITY_LINE_)
#define TEST_ASSERT_EQUAL_FLOAT(expected, actual) \
    TEST_ASSERT_EQUAL_FLOAT_MESSAGE(expected, actual, NULL)
#define TEST_ASSERT_LESS_THAN_FLOAT_MESSAGE(threshold, actual, message) \
    UnityAssertFloatOrder((UNITY_FLOAT)(threshold), (UNITY_FLOAT)(actual), 0, \
                          (message), UNITY_LINE_)
#define TEST_ASSERT_LESS_THAN_FLOAT(threshold, actual) \
    TEST_ASSERT_LESS_THAN_FLOAT_MESSAGE(threshold, actual, NULL)
#define TEST_ASSERT_GREATER_THAN_FLOAT_MESSAGE(threshold, actual, message) \
    UnityAssertFloatOrder((UNITY_FLOAT)(threshold), (UNITY_FLOAT)(actual), 1, \
                          (message), UNITY_LINE_)
#define TEST_ASSERT_GREATER_THAN_FLOAT(threshold, actual) \
    TEST_ASSERT_GREATER_THAN_FLOAT_MESSAGE(threshold, actual, NULL)

/* ---- Double (only with UNITY_INCLUDE_DOUBLE, as in Unity) --------------- */
#ifdef UNITY_INCLUDE_DOUBLE
#define TEST_ASSERT_DOUBLE_WITHIN_MESSAGE(delta, expected, actual, message) \
    UnityAssertDoublesWithin((UNITY_DOUBLE)(delta), (UNITY_DOUBLE)(expected), \
                             (UNITY_DOUBLE)(actual), (message), UNITY_LINE_)
#define TEST_ASSERT_EQUAL_DOUBLE_MESSAGE(expected, actual, message) \
    UnityAssertDoublesWithin((UNITY_DOUBLE)(expected) * UNITY_DOUBLE_PRECISION, \
                             (UNITY_DOUBLE)(expected), (UNITY_DOUBLE)(actual), \
                             (message), UNITY_LINE_)
#define TEST_ASSERT_LESS_THAN_DOUBLE_MESSAGE(threshold, actual, message) \
    UnityAssertDoubleOrder((UNITY_DOUBLE)(threshold), (UNITY_DOUBLE)(actual), 0, \
                           (message), UNITY_LINE_)
#define TEST_ASSERT_GREATER_THAN_DOUBLE_MESSAGE(threshold, actual, message) \
    UnityAssertDoubleOrder((UNITY_DOUBLE)(threshold), (UNITY_DOUBLE)(actual), 1, \
                           (message), UNITY_LINE_)
#else
#define TEST_ASSERT_DOUBLE_WITHIN_MESSAGE(delta, expected, actual, message) \
    UnityFail("Unity Double Precision Disabled", UNITY_LINE_)
#define TEST_ASSERT_EQUAL_DOUBLE_MESSAGE(expected, actual, message) \
    UnityFail("Unity Double Precision Disabled", UNITY_LINE_)
#define TEST_ASSERT_LESS_THAN_DOUBLE_MESSAGE(threshold, actual, message) \
    UnityFail("Unity Double Precision Disabled", UNITY_LINE_)
#define TEST_ASSERT_GREATER_THAN_DOUBLE_MESSAGE(threshold, actual, message) \
    UnityFail("Unity Double Precision Disabled", UNITY_LINE_)
#endif
#define TEST_ASSERT_DOUBLE_WITHIN(delta, expected, actual) \
    TEST_ASSERT_DOUBLE_WITHIN_MESSAGE(delta, expected, actual, NULL)
#define TEST_ASSERT_EQUAL_DOUBLE(expected, actual) \
    TEST_ASSERT_EQUAL_DOUBLE_MESSAGE(expected, actual, NULL)
#define TEST_ASSERT_LESS_THAN_DOUBLE(threshold, actual) \
    TEST_ASSERT_LESS_THAN_DOUBLE_MESSAGE(threshold, actual, NULL)
#define TEST_ASSERT_GREATER_THAN_DOUBLE(threshold, actual) \
    TEST_ASSERT_GREATER_THAN_DOUBLE_MESSAGE(threshold, actual, NULL)

#endif /* IGI_UNITY_SUBSET_H */
