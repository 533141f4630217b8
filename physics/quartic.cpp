#include "physics/quartic.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_poly.h>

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

bool earliestRoot(const double c[5], double min_root, double horizon, double& root) {
  (void)horizon;
  return earliestRootGsl(c, min_root, root);
}

}  // namespace ghostball::physics
