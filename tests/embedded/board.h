/* What start.c gives the Cortex-M test programs. */
#ifndef EMB_BOARD_H
#define EMB_BOARD_H
#include <stdint.h>
void emb_ticks_start(void);  /* starts SysTick (call once, before emb_ticks) */
uint64_t emb_ticks(void);    /* SysTick ticks since emb_ticks_start */
#endif
