/* Counting wrappers of the software double routines (double_routines.h lists them). Linked
   with -Wl,--wrap=symbol for each, every call the program (libm included) makes to symbol
   reaches __wrap_symbol here, which counts it in its own counter, emb_calls_symbol, and calls
   the routine itself, __real_symbol. The __aeabi_ routines take and return doubles in core registers even
   in a hard-float build (the run-time ABI's base convention): pcs("aapcs") says so. */
#include "double_wrap.h"

/* One counter per routine, by name (the assembly wrappers below address theirs by name). */
#define EMB_DOUBLE(name, kind) unsigned long emb_calls_##name;
#include "double_routines.h"
#undef EMB_DOUBLE
static unsigned long *const counter[EMB_DOUBLE_COUNT] = {
#define EMB_DOUBLE(name, kind) &emb_calls_##name,
#include "double_routines.h"
#undef EMB_DOUBLE
};
const char *const emb_double_name[EMB_DOUBLE_COUNT] = {
#define EMB_DOUBLE(name, kind) #name,
#include "double_routines.h"
#undef EMB_DOUBLE
};

#define AEABI __attribute__((pcs("aapcs")))
#define WRAP(name, result, params, args, pcs)       \
  result __real_##name params pcs;                  \
  result __wrap_##name params pcs;                  \
  result __wrap_##name params {                     \
    emb_calls_##name++;                      \
    return __real_##name args;                      \
  }
#define WRAP_DD_D(n) WRAP(n, double, (double a, double b), (a, b), AEABI)
#define WRAP_D_D(n) WRAP(n, double, (double a), (a), AEABI)
#define WRAP_DD_I(n) WRAP(n, int, (double a, double b), (a, b), AEABI)
#define WRAP_D_F(n) WRAP(n, float, (double a), (a), AEABI)
#define WRAP_D_I(n) WRAP(n, int, (double a), (a), AEABI)
#define WRAP_D_U(n) WRAP(n, unsigned, (double a), (a), AEABI)
#define WRAP_D_L(n) WRAP(n, long long, (double a), (a), AEABI)
#define WRAP_D_UL(n) WRAP(n, unsigned long long, (double a), (a), AEABI)
#define WRAP_F_D(n) WRAP(n, double, (float a), (a), AEABI)
#define WRAP_I_D(n) WRAP(n, double, (int a), (a), AEABI)
#define WRAP_U_D(n) WRAP(n, double, (unsigned a), (a), AEABI)
#define WRAP_L_D(n) WRAP(n, double, (long long a), (a), AEABI)
#define WRAP_UL_D(n) WRAP(n, double, (unsigned long long a), (a), AEABI)
#define WRAP_M_D_D(n) WRAP(n, double, (double a), (a), )
#define WRAP_M_DD_D(n) WRAP(n, double, (double a, double b), (a, b), )
#define WRAP_M_FREXP(n) WRAP(n, double, (double a, int *e), (a, e), )
#define WRAP_M_LDEXP(n) WRAP(n, double, (double a, int e), (a, e), )
/* The flag-setting comparisons keep every core register but ip and lr: the counter is raised
   with r0 and r1 saved, then the routine is entered by a tail branch, so its flags are what the
   caller sees. */
#define WRAP_CD(n)                                                                      \
  __asm__(".text\n .thumb\n .syntax unified\n .align 1\n .global __wrap_" #n "\n"           \
          " .thumb_func\n .type __wrap_" #n ", %function\n"                                  \
          "__wrap_" #n ":\n"                                                                 \
          " push {r0, r1}\n"                                                                 \
          " ldr r0, =emb_calls_" #n "\n"                                                     \
          " ldr r1, [r0]\n"                                                                  \
          " adds r1, #1\n"                                                                   \
          " str r1, [r0]\n"                                                                  \
          " pop {r0, r1}\n"                                                                  \
          " b __real_" #n "\n"                                                               \
          " .ltorg\n");

#define EMB_DOUBLE(name, kind) WRAP_##kind(name)
#include "double_routines.h"
#undef EMB_DOUBLE

unsigned long emb_double_count(int k) { return k >= 0 && k < EMB_DOUBLE_COUNT ? *counter[k] : 0; }

unsigned long emb_double_total(void) {
  unsigned long n = 0;
  int k;
  for (k = 0; k < EMB_DOUBLE_COUNT; k++) n += *counter[k];
  return n;
}

void emb_double_reset(void) {
  int k;
  for (k = 0; k < EMB_DOUBLE_COUNT; k++) *counter[k] = 0;
}
