/* The counters of double_wrap.c: one per routine of double_routines.h. */
#ifndef EMB_DOUBLE_WRAP_H
#define EMB_DOUBLE_WRAP_H
enum {
#define EMB_DOUBLE(name, kind) EMB_DOUBLE_ID_##name,
#include "double_routines.h"
#undef EMB_DOUBLE
  EMB_DOUBLE_COUNT
};
extern const char *const emb_double_name[EMB_DOUBLE_COUNT];
unsigned long emb_double_count(int k); /* calls of routine k since the last reset */
unsigned long emb_double_total(void);  /* the sum of the counters */
void emb_double_reset(void);           /* zeroes them */
#endif
