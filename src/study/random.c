/* random.c: the counter-based sample generator and the normal quantile (docs/studies.md 2) */
/* SPDX-License-Identifier: MIT */
#include <math.h>

#include "rs_study.h"

#define GOLDEN 0x9e3779b97f4a7c15ULL

/* SplitMix64's output function (one step of its Weyl sequence, then the
 * variant-13 finaliser of MurmurHash3): a bijection of 64-bit words. */
static uint64_t mix(uint64_t z)
{
    z += GOLDEN;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

uint64_t rs_study_hash(uint64_t seed, uint64_t sample, uint64_t input)
{
    return mix(mix(mix(seed) ^ sample) ^ ((input + 1) * GOLDEN));
}

double rs_study_uniform(uint64_t seed, uint64_t sample, uint64_t input)
{
    return ((double)(rs_study_hash(seed, sample, input) >> 11) + 0.5) * 0x1p-53;
}

double rs_study_normal_quantile(double p)
{
    static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                               1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
    static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                               6.680131188771972e+01,  -1.328068155288572e+01};
    static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                               -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
    static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                               3.754408661907416e+00};
    const double p_low = 0.02425;
    if (!(p > 0 && p < 1)) return NAN;
    double x;
    if (p < p_low || p > 1 - p_low) {
        double q = sqrt(-2 * log(p < p_low ? p : 1 - p));
        x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
        if (p > 1 - p_low) x = -x;
    } else {
        double q = p - 0.5, r = q * q;
        x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
            (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
    }
    /* one Halley step on Phi(x) - p, Phi from erfc (accurate in both tails) */
    double e = 0.5 * erfc(-x / sqrt(2.0)) - p;
    double u = e * sqrt(2 * RS_PI) * exp(0.5 * x * x);
    return x - u / (1 + 0.5 * x * u);
}

double rs_study_input_sigma(const rs_study_input *in)
{
    return in->distribution == RS_STUDY_UNIFORM ? in->plus_minus / sqrt(3.0) : in->plus_minus / 3.0;
}

double rs_study_value(const rs_study_input *in, double u)
{
    if (in->distribution == RS_STUDY_UNIFORM) return in->nominal + in->plus_minus * (2 * u - 1);
    return in->nominal + in->plus_minus / 3.0 * rs_study_normal_quantile(u);
}

void rs_study_sample(const rs_study_plan *p, long i, double *x)
{
    for (int j = 0; j < p->n_inputs; j++)
        x[j] = rs_study_value(&p->inputs[j], rs_study_uniform(p->seed, (uint64_t)i, (uint64_t)j));
}
