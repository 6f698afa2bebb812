/* isd — one BLAS thread for isd's small dense problems.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_BLAS_THREADS_H
#define ISD_ISD_BLAS_THREADS_H

/* Limit a threaded BLAS the process is linked with (OpenBLAS, BLIS, MKL) to
 * one thread: isd's matrices have a few dozen rows at most, where worker
 * threads only spin a second core, and isd's own threads (ISD_THREADS)
 * already use the cores for sweeps.  Each library's setter is looked up by
 * name in the loaded objects, so nothing more is linked and a single-
 * threaded BLAS is left alone.  A thread count the user gave the BLAS in
 * its environment (OPENBLAS_NUM_THREADS, GOTO_NUM_THREADS,
 * BLIS_NUM_THREADS, MKL_NUM_THREADS or OMP_NUM_THREADS, set and not empty)
 * is respected: nothing is changed.  Returns the number of setters called.
 * Call at start-up, before threads that use BLAS are started; calling it
 * again does no harm. */
int isd_blas_single_thread(void);

#endif
