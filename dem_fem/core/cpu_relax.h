// The CPU hint inside a spin-wait (the flag wait of the fused sphere stage,
// sphere_pipeline.cpp). It tells the core that this loop only polls: the sibling
// hyper-thread gets the issue slots, and on x86 the exit from the loop does not pay for
// a memory-order mis-speculation when the flag changes. x86: `pause`; aarch64: `yield`
// (a hint, a no-op on cores without SMT); other CPUs: nothing, the loop just spins
// (the wait still hands the core to the OS after a while). Changes no result.
#pragma once

namespace voidspan::dem {

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__) || defined(__arm__)
  __asm__ __volatile__("yield" ::: "memory");
#endif
}

}  // namespace voidspan::dem
