/*
 * startup.c -- vector table and reset handler of the bare-metal test harness
 * (Cortex-M4F on mps2-an386, Cortex-M7 on mps2-an500).
 *
 * Reset: copy .data from its load address, zero .bss, enable the FPU
 * (CPACR, full access to CP10/CP11), run main() and hand its return value to
 * the host as the emulator's exit status (semihosting).  Faults print their
 * name and exit with status 100 + exception number.
 */
#include <stdint.h>

#include "igi_semihost.h"

int main(void);
void Reset_Handler(void);
void igi_fault_handler(void);

/* Symbols of the linker script (mps2.ld). */
extern uint32_t __data_load__[], __data_start__[], __data_end__[];
extern uint32_t __bss_start__[], __bss_end__[];
extern uint32_t __stack_top__[];

#define SCB_CPACR (*(volatile uint32_t *)0xE000ED88u)
#define SCB_ICSR (*(volatile uint32_t *)0xE000ED04u)

void Reset_Handler(void)
{
    uint32_t *src = __data_load__;
    uint32_t *dst = __data_start__;
    int rc;

    while (dst < __data_end__) {
        *dst++ = *src++;
    }
    for (dst = __bss_start__; dst < __bss_end__; dst++) {
        *dst = 0u;
    }
#if defined(__ARM_FP)
    SCB_CPACR |= (0xFu << 20); /* CP10, CP11: full access */
    __asm__ volatile("dsb\n\tisb" ::: "memory");
#endif
    rc = main();
    igi_semihost_exit(rc);
}

void igi_fault_handler(void)
{
    static const char *const names[] = {"?", "Reset", "NMI", "HardFault",
                                        "MemManage", "BusFault", "UsageFault"};
    uint32_t exc = SCB_ICSR & 0x1FFu; /* VECTACTIVE */
    igi_target_flush();
    igi_semihost_write0("\nigi target: fault: ");
    igi_semihost_write0(exc < 7u ? names[exc] : "unexpected interrupt");
    igi_semihost_write0("\n");
    igi_semihost_exit(100 + (int)exc);
}

typedef void (*igi_vector)(void);

/* 16 system exceptions + 32 external interrupts: all faults and interrupts
 * go to igi_fault_handler (the tests use none). */
__attribute__((section(".isr_vector"), used))
static const igi_vector vector_table[48] = {
    (igi_vector)(uintptr_t)__stack_top__, /* initial MSP */
    Reset_Handler,
    igi_fault_handler, igi_fault_handler, igi_fault_handler, igi_fault_handler,
    igi_fault_handler, 0, 0, 0, 0,
    igi_fault_handler, igi_fault_handler, 0, igi_fault_handler,
    igi_fault_handler,
    igi_fault_handler, igi_fault_handler, igi_fault_handler, igi_fault_handler,
    igi_fault_handler, igi_fault_handler, igi_fault_handler, igi_fault_handler,
    igi_fault_handler, igi_fault_handler, igi_fault_handler, igi_fault_handler,
    igi_fault_handler, igi_fault_handler, igi_fault_handler, igi_fault_handler,
    igi_fault_handler, igi_fault_handler, igi_fault_handler, igi_fault_handler,
    igi_fault_handler, igi_fault_handler, igi_fault_handler, igi_fault_handler,
    igi_fault_handler, igi_fault_handler, igi_fault_handler, igi_fault_handler,
    igi_fault_handler, igi_fault_handler, igi_fault_handler, igi_fault_handler,
};
