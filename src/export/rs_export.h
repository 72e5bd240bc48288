/* rs_export.h: CalculiX (ccx 2.x) input decks of a case's helix, and the seat forces read back from ccx's .dat */
/* SPDX-License-Identifier: MIT */
#ifndef RS_EXPORT_H
#define RS_EXPORT_H

#include "rs_formula.h"
#include "rs_geom.h"
#include "rs_util.h"

/* CalculiX expands a B32 beam of SECTION=CIRC into C3D20 bricks whose 8-node
 * section has J = 0.97810 (measured on a straight bar in torsion, docs/helix.md
 * 8 item 4; docs/toolchain.md 9 says 0.97663, which leaves the beam 0.15 %
 * stiff) and A = 0.98822 of the circle's: the deck's diameter is
 * d 0.97810^(-1/4), restoring J, and its density is scaled so that the
 * brick's mass per length is rho pi d^2/4 again. */
#define RS_CCX_J_RATIO 0.97810
#define RS_CCX_A_RATIO 0.98822
/* seated elements are this much stiffer (ccx cannot hold beam rotations) */
#define RS_CCX_SEAT_STIFFENING 1000.0

/* Job name of the deck for offset index i: "<spring>_za<i>" (ccx -i JOB). */
void rs_export_ccx_job(const rs_spring *s, int offset_index, char *job, size_t size);

/* Write DIR/JOB.inp for the free-spring mesh m (docs/helix.md 8): nodes
 * shifted by z_a along z (the shaft axis is x through the origin), one B32
 * element per mesh element with its mid-side node at the chord midpoint (the
 * same polygon rotspring solves), the seated nodes' translations held, the
 * precompression l = L_0 - L in a first NLGEOM step (4 increments), then one
 * NLGEOM step per speed with CENTRIF about x.  RS_OK or RS_ERR_IO / RS_ERR_INPUT. */
int rs_export_ccx_deck(const char *dir, const char *job, const rs_mesh *m, const rs_spring *s, double z_a,
                       int n_speed, const double *omega, rs_diag *d);

/* Read DIR/JOB.dat of that deck and form rotspring's seat forces (theory.md
 * 1: compressive > 0) for each speed: the RF sums over each seat's nodes plus
 * the CENTRIF share that lands on those nodes (ccx's RF leaves it out), from
 * the deformed positions.  c_a, c_h: n_speed each.  RS_OK, RS_ERR_IO (no
 * file), RS_ERR_INPUT (a step missing or a line not understood: message
 * names FILE:LINE). */
int rs_export_ccx_read(const char *dir, const char *job, const rs_mesh *m, const rs_spring *s, double z_a,
                       int n_speed, const double *omega, double *c_a, double *c_h, rs_diag *d);

#endif /* RS_EXPORT_H */
