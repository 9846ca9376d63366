#!/bin/sh
# Runs one Cortex-M program of tests/embedded under QEMU: qemu.sh MACHINE PROGRAM.ELF
# (mps2-an386: Cortex-M4F; mps2-an500: Cortex-M7). Semihosting carries printf and exit to
# the host; -icount shift=0 makes the guest's clock count instructions (SysTick ticks once
# per 40 of them), so the instruction counts the program prints are exact and repeatable.
# A hung program fails after EMB_TIMEOUT seconds (default 120) instead of blocking the suite.
machine=$1
elf=$2
timeout "${EMB_TIMEOUT:-120}" qemu-system-arm -M "$machine" -nographic -monitor none -serial none \
  -semihosting-config enable=on,target=native -icount shift=0 -kernel "$elf" </dev/null
rc=$?
[ $rc -eq 124 ] && echo "qemu.sh: $elf on $machine did not finish in ${EMB_TIMEOUT:-120} s"
exit $rc
