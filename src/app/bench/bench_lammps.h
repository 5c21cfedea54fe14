// `debrisbox bench --vs-lammps`: the same scenes timed in debrisbox and in LAMMPS, in one run. Each case (a
// flow of 1 000 disks on a 30° slope over a fixed-disk bed, and settled piles of the bench's sizes) is set up
// once, exported with export_lammps (src/interop) and timed repeatedly, interleaved (debrisbox, LAMMPS on one
// core, LAMMPS on two MPI ranks; again), from the same start state for the same steps. Both are timed over
// their run loop only: debrisbox's steps here, LAMMPS's "Loop time" line; debrisbox and the one-core LAMMPS
// bound to the same CPU. Not a test: it reports, it never fails on a number.
#pragma once

#include "app/bench/bench_lammps_table.h"

namespace debrisbox {

// Exit 2 when the options are refused or lmp or mpirun is not on PATH; 0 after printing the table.
int bench_vs_lammps(const VsLammpsOptions& options);

}  // namespace debrisbox
