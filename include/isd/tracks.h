/* isd — left and right road tracks for the full car.
 *
 * A pair holds one reference to each road (the same road twice when both
 * tracks are one road).  An ISO 8608 pair with correlated tracks uses the
 * constant-coherence model
 *     zR = rho zL + sqrt(1 - rho^2) zI
 * with zL, zI two independent ISO 8608 roads of the same class (the
 * harmonic superposition of road.h, seeds `seed` and a second seed
 * derived from it).  Both tracks then have the ISO spectrum Gd(n), and
 * their cross-spectral density is rho Gd(n) at every spatial frequency
 * (in expectation over the random phases): rho is the normalised
 * cross-spectrum, rho^2 the magnitude-squared coherence.  rho = 1 gives
 * the same road on both tracks, rho = 0 independent tracks.  This is the
 * frequency-independent special case of the two-track models of Dodds &
 * Robson ("The description of road surface roughness", J. Sound Vib.
 * 31(2), 1973), whose isotropic surface has a coherence that falls with
 * n times the track width; the constant form is the one the exact RMS of
 * isd_full_rms takes (rho there is the same number), so the two can be
 * compared directly.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef ISD_ISD_TRACKS_H
#define ISD_ISD_TRACKS_H

#include <stddef.h>
#include <stdint.h>

#include "isd/diag.h"
#include "isd/road.h"
#include "isd/status.h"

struct isd_tracks {
	struct isd_road *left;  /* under the left wheels (one reference) */
	struct isd_road *right; /* under the right wheels (one reference) */
};

/* Take a reference to each road (both non-NULL; they may be the same).
 * ISD_E_ARG naming the missing one. */
enum isd_status isd_tracks_init(struct isd_tracks *tr, struct isd_road *left,
                                struct isd_road *right, struct isd_diag *dg) ISD_MUST_CHECK;
/* Drop both references and zero the pair (NULL-safe, idempotent). */
void isd_tracks_fini(struct isd_tracks *tr);

/* The ISO 8608 pair of the header comment: Gd(n0) = gd0 [m^3] > 0, the
 * band [n_min, n_max] cycles/m and N harmonics per road as
 * isd_road_iso8608_gd, -1 <= rho <= 1 (rho = 1: both tracks are the left
 * road; rho = 0: independent; a negative rho mirrors the shared part).
 * The independent road uses seed ^ ISD_TRACKS_SEED_MIX.  *out gets new
 * references (fini it).  ISD_E_ARG naming the parameter, ISD_E_NOMEM. */
#define ISD_TRACKS_SEED_MIX UINT64_C(0x9e3779b97f4a7c15)
enum isd_status isd_tracks_iso8608(double gd0, uint64_t seed, double n_min, double n_max, size_t N,
                                   double rho, struct isd_tracks *out,
                                   struct isd_diag *dg) ISD_MUST_CHECK;

#endif
