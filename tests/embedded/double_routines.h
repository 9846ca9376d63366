/* The software double routines and double libm functions that the Cortex-M double counter
   wraps (test_doubles.c, double_wrap.c). One line each: EMB_DOUBLE(symbol, kind), kind its
   signature (below). The Makefile reads the symbols from these lines to make the linker flags
   -Wl,--wrap=symbol, so this list is the only place to add one.
   The __aeabi_ routines (libgcc, the ARM run-time ABI) are what the compiler calls for each
   double operation without double-precision hardware; libm's double functions do their work
   through them as well (those calls are counted too, under the routine). */
/* kinds: DD_D double(double, double), D_D double(double), DD_I int(double, double),
   D_F float(double), D_I int(double), D_U unsigned(double), D_L long long(double),
   D_UL unsigned long long(double), F_D double(float), I_D double(int), U_D double(unsigned),
   L_D double(long long), UL_D double(unsigned long long), CD the flag-setting comparisons
   (they return the result in the processor's flags: wrapped in assembly),
   M_* libm's functions, called with the ordinary (hard-float) convention. */
EMB_DOUBLE(__aeabi_dadd, DD_D)
EMB_DOUBLE(__aeabi_dsub, DD_D)
EMB_DOUBLE(__aeabi_drsub, DD_D)
EMB_DOUBLE(__aeabi_dmul, DD_D)
EMB_DOUBLE(__aeabi_ddiv, DD_D)
EMB_DOUBLE(__aeabi_dneg, D_D)
EMB_DOUBLE(__aeabi_dcmpeq, DD_I)
EMB_DOUBLE(__aeabi_dcmplt, DD_I)
EMB_DOUBLE(__aeabi_dcmple, DD_I)
EMB_DOUBLE(__aeabi_dcmpge, DD_I)
EMB_DOUBLE(__aeabi_dcmpgt, DD_I)
EMB_DOUBLE(__aeabi_dcmpun, DD_I)
EMB_DOUBLE(__aeabi_cdcmpeq, CD)
EMB_DOUBLE(__aeabi_cdcmple, CD)
EMB_DOUBLE(__aeabi_cdrcmple, CD)
EMB_DOUBLE(__aeabi_d2f, D_F)
EMB_DOUBLE(__aeabi_d2iz, D_I)
EMB_DOUBLE(__aeabi_d2uiz, D_U)
EMB_DOUBLE(__aeabi_d2lz, D_L)
EMB_DOUBLE(__aeabi_d2ulz, D_UL)
EMB_DOUBLE(__aeabi_f2d, F_D)
EMB_DOUBLE(__aeabi_i2d, I_D)
EMB_DOUBLE(__aeabi_ui2d, U_D)
EMB_DOUBLE(__aeabi_l2d, L_D)
EMB_DOUBLE(__aeabi_ul2d, UL_D)
EMB_DOUBLE(sqrt, M_D_D)
EMB_DOUBLE(floor, M_D_D)
EMB_DOUBLE(ceil, M_D_D)
EMB_DOUBLE(exp, M_D_D)
EMB_DOUBLE(exp2, M_D_D)
EMB_DOUBLE(log, M_D_D)
EMB_DOUBLE(log2, M_D_D)
EMB_DOUBLE(pow, M_DD_D)
EMB_DOUBLE(fmax, M_DD_D)
EMB_DOUBLE(fmin, M_DD_D)
EMB_DOUBLE(frexp, M_FREXP)
EMB_DOUBLE(ldexp, M_LDEXP)
