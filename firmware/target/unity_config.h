/*
 * unity_config.h -- Unity configuration for the bare-metal target (included
 * by unity.h when UNITY_INCLUDE_CONFIG_H is defined, which the cross build
 * does): Unity's output goes through the semihosting console, one line per
 * SYS_WRITE0, instead of newlib's stdio.
 */
#ifndef IGI_UNITY_CONFIG_H
#define IGI_UNITY_CONFIG_H

#define UNITY_OUTPUT_CHAR(a) igi_target_putchar(a)
#define UNITY_OUTPUT_CHAR_HEADER_DECLARATION igi_target_putchar(int)
#define UNITY_OUTPUT_FLUSH() igi_target_flush()
#define UNITY_OUTPUT_FLUSH_HEADER_DECLARATION igi_target_flush(void)

#endif /* IGI_UNITY_CONFIG_H */
