// The NRLMSISE-00 parameter tables (Picone, Hedin, Drob & Aikin 2002), with the names and
// index layout of the NRL distribution's block data GTD7BK, so that the model code can be read
// side by side with the model's description: pt (temperature), pd (He, O, N2, TLB, O2, Ar, H, N,
// hot O), ps (S parameter), pdl (turbopause), ptm and pdm (lower boundary), ptl and pma (lower
// thermosphere and middle atmosphere temperatures), pavgm (middle-atmosphere averages). 0-based.
#pragma once

namespace sk::nrlmsise00_coefficients {

extern const double* const pt;        // [150]
extern const double* const ps;        // [150]
extern const double* const pd[9];     // [9][150]
extern const double* const pdl[2];    // [2][25]
extern const double* const ptm;       // [10]
extern const double* const pdm[8];    // [8][10]
extern const double* const ptl[4];    // [4][100]
extern const double* const pma[10];   // [10][100]
extern const double* const pavgm;     // [10]

}  // namespace sk::nrlmsise00_coefficients
