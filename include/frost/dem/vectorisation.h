#pragma once

namespace frost
{
  namespace dem
  {
    /**
     * Whether the hot loops of frost-dem (the pairs' geometry, the damped leapfrog, the skin
     * check) take two pairs or grains at a time with SSE2, where the build targets it (every
     * x86-64 build), or one at a time. In a default x86-64 build both give bitwise the same
     * results for every finite value (doc/dem.md, "The pair loop in two passes"), and the switch
     * is there so that a test can show it. Without SSE2 both are the scalar loops; with
     * FROST_NATIVE=ON the compiler may fuse multiply-adds differently in the two. On by
     * default; process-wide, and not to be changed while RVEs are stepped on other threads.
     */
    bool
    vectorised_loops();

    /// Sets what vectorised_loops() returns.
    void
    set_vectorised_loops(bool on);
  } // namespace dem
} // namespace frost
