#include "physics/quartic.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_poly.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "physics/constants.h"

namespace ghostball::physics {
namespace {

// One GSL workspace per thread, allocated on first use and reused for every solve, so that
// simulating a shot allocates nothing (FastFiz allocates one per solve).
class QuarticWorkspace {
 public:
  QuarticWorkspace() : w_(gsl_poly_complex_workspace_alloc(5)) {}
  ~QuarticWorkspace() { gsl_poly_complex_workspace_free(w_); }
  QuarticWorkspace(const QuarticWorkspace&) = delete;
  QuarticWorkspace& operator=(const QuarticWorkspace&) = delete;
  gsl_poly_complex_workspace* get() { return w_; }

 private:
  gsl_poly_complex_workspace* w_;
};

// GSL's default error handler aborts; FastFiz relies on error codes instead.
const bool kGslHandlerOff = [] {
  gsl_set_error_handler_off();
  return true;
}();

}  // namespace

bool earliestRootGsl(const double c[5], double min_root, double& root) {
  (void)kGslHandlerOff;
  if (c[4] == 0.0) return false;
  thread_local QuarticWorkspace workspace;
  double z[8];
  if (gsl_poly_complex_solve(c, 5, workspace.get(), z) != GSL_SUCCESS) return false;
  bool found = false;
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    const double re = z[2 * k];
    const double im = z[2 * k + 1];
    if (std::fabs(im) < kRootImaginaryCutoff && re > min_root && re < best) {
      best = re;
      found = true;
    }
  }
  if (found) root = best;
  return found;
}

namespace {

// Bernstein coefficients of a quartic on [0, 1]: the polynomial lies between their minimum and
// maximum there (convex hull property), which makes the test below conservative by construction.
struct Bernstein {
  double b[5];
};

Bernstein toBernstein(const double a[5]) {
  return {{a[0], a[0] + a[1] / 4.0, a[0] + a[1] / 2.0 + a[2] / 6.0,
           a[0] + 0.75 * a[1] + a[2] / 2.0 + a[3] / 4.0, a[0] + a[1] + a[2] + a[3] + a[4]}};
}

// de Casteljau split at s = 1/2.
void split(const Bernstein& p, Bernstein& left, Bernstein& right) {
  double w[5];
  for (int k = 0; k < 5; ++k) w[k] = p.b[k];
  for (int level = 1; level < 5; ++level) {
    left.b[level - 1] = w[0];
    right.b[5 - level] = w[4 - level + 1];
    for (int k = 0; k < 5 - level; ++k) w[k] = 0.5 * (w[k] + w[k + 1]);
  }
  left.b[4] = w[0];
  right.b[0] = w[0];
}

}  // namespace

RootScan scanForFirstRoot(const double c[5], double t0, double t1, double& root) {
  constexpr double kRoundingUnit = 2.220446049250313e-16;
  if (!(t1 > t0) || t0 < 0.0) return RootScan::kUndecided;
  // Margin: GSL's roots are exact for a polynomial perturbed by a small multiple of the
  // rounding unit times the coefficients; a 1e-10 relative margin (about 5e5 ulps) keeps any
  // root GSL could report, including complex pairs with |Im| < 1e-11, on the GSL path.
  double magnitude = 0.0;
  double power = 1.0;
  for (int k = 0; k < 5; ++k) {
    magnitude += std::fabs(c[k]) * power;
    power *= t1;
  }
  const double margin = 1e-10 * magnitude + 1e-14;
  // Taylor shift to t0 and scale to the unit interval: t = t0 + width·s.
  double a[5] = {c[0], c[1], c[2], c[3], c[4]};
  for (int k = 0; k < 4; ++k) {
    for (int i = 3; i >= k; --i) a[i] += t0 * a[i + 1];
  }
  const double width = t1 - t0;
  double scale = 1.0;
  for (int k = 0; k < 5; ++k) {
    a[k] *= scale;
    scale *= width;
  }
  // Depth-first, leftmost piece first, with a fixed budget.
  struct Piece {
    Bernstein p;
    double lo, hi;  // in s
  };
  constexpr int kMaxPieces = 32;
  constexpr int kStackSize = 12;
  Piece stack[kStackSize];
  int top = 0;
  stack[top++] = {toBernstein(a), 0.0, 1.0};
  int pieces = 0;
  while (top > 0) {
    const Piece piece = stack[--top];
    const double* b = piece.p.b;
    // Pieces to the left were shown positive, so b[0] (the value at the left end) can only
    // be small for the first piece: the quartic starts near zero, GSL decides.
    if (b[0] <= margin) return RootScan::kUndecided;
    if (b[1] > margin && b[2] > margin && b[3] > margin && b[4] > margin) continue;
    // Strictly decreasing coefficients mean f' < 0 on the piece: one simple root, no
    // near-double root GSL could see as a complex pair, so refine it here.
    if (b[4] < -margin && b[1] < b[0] && b[2] < b[1] && b[3] < b[2] && b[4] < b[3]) {
      double lo = t0 + width * piece.lo;
      double hi = t0 + width * piece.hi;
      double t = lo + (hi - lo) * b[0] / (b[0] - b[4]);
      for (int iteration = 0; iteration < 60 && hi - lo > 1e-15 * (1.0 + hi); ++iteration) {
        const double f = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * c[4])));
        if (f > 0.0) {
          lo = t;
        } else if (f < 0.0) {
          hi = t;
        } else {
          break;
        }
        const double df = c[1] + t * (2.0 * c[2] + t * (3.0 * c[3] + t * 4.0 * c[4]));
        double next = df < 0.0 ? t - f / df : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        const bool converged = std::fabs(next - t) <= 1e-15 * (1.0 + t);
        t = next;
        if (converged) break;
      }
      // GSL's value of a root is off by about (its backward error) / |f'|. Keep only roots
      // where that is far below a nanosecond (1e3 ulps of the terms' size at the root); shallow
      // hits, whose entry and exit roots nearly merge, go to GSL.
      const double slope = c[1] + t * (2.0 * c[2] + t * (3.0 * c[3] + t * 4.0 * c[4]));
      const double size_at_root =
          std::fabs(c[0]) +
          t * (std::fabs(c[1]) +
               t * (std::fabs(c[2]) + t * (std::fabs(c[3]) + t * std::fabs(c[4]))));
      if (!(std::fabs(slope) * kMaxRootError > 1e3 * kRoundingUnit * size_at_root)) {
        return RootScan::kUndecided;
      }
      root = t;
      return RootScan::kSimpleRoot;
    }
    if (++pieces > kMaxPieces || top + 2 > kStackSize) return RootScan::kUndecided;
    Bernstein left, right;
    split(piece.p, left, right);
    const double mid = 0.5 * (piece.lo + piece.hi);
    stack[top++] = {right, mid, piece.hi};
    stack[top++] = {left, piece.lo, mid};
  }
  return RootScan::kNoRoot;
}

bool quarticClearlyPositive(const double c[5], double t0, double t1) {
  double root = 0.0;
  return scanForFirstRoot(c, t0, t1, root) == RootScan::kNoRoot;
}

}  // namespace ghostball::physics
