// Serializes calls into MUMPS, the sparse solver inside Debian's Ipopt.
//
// MUMPS keeps Fortran module-level state (dmumps_load's LOAD_FLOPS, for one), so two
// threads in it at once abort the program ("Attempt to DEALLOCATE unallocated
// 'load_flops'") — seen as soon as two study workers fell back on Ipopt together. The
// statics code (model/ipopt_statics.cpp) calls Ipopt from any thread, so until it holds
// a lock itself, this file interposes MUMPS's C entry point dmumps_c, which Ipopt calls
// through the PLT: the program's own definition takes precedence, takes a process-wide
// lock and forwards to the library's. It is harmless once the statics code has a lock.
#pragma once

namespace ankle {

// True when the interposer is in place (it always is in a program linked with ankle_app;
// calling this also makes sure the linker keeps it).
bool mumpsCallsSerialized();

}  // namespace ankle
