#include "geometry/geodesic/cholmod_supernodal.h"

#include "geometry/error.h"

#include <cholmod.h>
#include <cstring>
#include <dlfcn.h>
#include <mutex>
#include <string>

// Runs every OpenMP parallel region of the process inline (see the header). libgomp's own
// GOMP_parallel starts a thread team; an executable's definition takes precedence for the
// shared libraries' references. Work-sharing calls inside a region then see a team of one.
extern "C" void GOMP_parallel(void (*fn)(void*), void* data, unsigned /*num_threads*/,
                              unsigned /*flags*/) {
    fn(data);
}

namespace ramus::geometry {
namespace {

// CHOLMOD's supernodal numeric code calls BLAS/LAPACK from whichever thread factorizes. Debian's
// serial (and OpenMP) OpenBLAS are not safe to call from two threads at once (concurrent
// factorizations failed as "not positive definite"); the pthread build and reference BLAS are.
// With the pthread build, BLAS runs on one thread per caller (the heat and Poisson factorizations
// are the parallelism); otherwise every numeric call takes a process-wide lock.
struct BlasPolicy {
    bool serialize = false;
    std::mutex mutex;
};

BlasPolicy& blas_policy() {
    static BlasPolicy* policy = [] {
        auto* p = new BlasPolicy;
        using GetParallel = int (*)();
        using SetThreads = void (*)(int);
        const auto get_parallel =
            reinterpret_cast<GetParallel>(dlsym(RTLD_DEFAULT, "openblas_get_parallel"));
        const auto set_threads =
            reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
        if (get_parallel != nullptr) {
            const int mode = get_parallel(); // 0 sequential, 1 pthreads, 2 OpenMP
            p->serialize = mode != 1;
            if (mode == 1 && set_threads != nullptr) {
                set_threads(1);
            }
        }
        return p;
    }();
    return *policy;
}

// Holds the BLAS lock when the policy asks for it.
class BlasGuard {
public:
    BlasGuard() : policy_(blas_policy()) {
        if (policy_.serialize) {
            policy_.mutex.lock();
        }
    }
    ~BlasGuard() {
        if (policy_.serialize) {
            policy_.mutex.unlock();
        }
    }
    BlasGuard(const BlasGuard&) = delete;
    BlasGuard& operator=(const BlasGuard&) = delete;

private:
    BlasPolicy& policy_;
};

void start_common(cholmod_common& c) {
    cholmod_start(&c);
    c.print = 0; // errors become SolverError, not stderr text
    c.supernodal = CHOLMOD_SUPERNODAL;
    c.nmethods = 1;
    c.method[0].ordering = CHOLMOD_NATURAL; // the matrix arrives AMD-ordered
    c.postorder = 1;
    c.final_ll = 1;
}

// A cholmod_sparse view of an Eigen upper triangle (no copy).
cholmod_sparse view(const Eigen::SparseMatrix<double>& upper) {
    cholmod_sparse a{};
    a.nrow = a.ncol = static_cast<size_t>(upper.rows());
    a.nzmax = static_cast<size_t>(upper.nonZeros());
    a.p = const_cast<int*>(upper.outerIndexPtr());
    a.i = const_cast<int*>(upper.innerIndexPtr());
    a.x = const_cast<double*>(upper.valuePtr());
    a.stype = 1;
    a.itype = CHOLMOD_INT;
    a.xtype = CHOLMOD_REAL;
    a.dtype = CHOLMOD_DOUBLE;
    a.sorted = 1;
    a.packed = 1;
    return a;
}

} // namespace

struct CholmodSymbolic::State {
    cholmod_common common{};
    cholmod_factor* L = nullptr;
};

CholmodSymbolic::CholmodSymbolic(const Eigen::SparseMatrix<double>& upper)
    : state_(std::make_unique<State>()) {
    start_common(state_->common);
    cholmod_sparse a = view(upper);
    state_->L = cholmod_analyze(&a, &state_->common);
    if (state_->L == nullptr || state_->common.status < CHOLMOD_OK) {
        throw SolverError("CHOLMOD analysis failed (status " +
                          std::to_string(state_->common.status) + ")");
    }
    flops_ = state_->common.fl;
}

CholmodSymbolic::~CholmodSymbolic() {
    if (state_) {
        cholmod_free_factor(&state_->L, &state_->common);
        cholmod_finish(&state_->common);
    }
}

double CholmodSymbolic::factor_entries() const {
    return static_cast<double>(state_->L->xsize);
}

struct CholmodFactor::State {
    cholmod_common common{};
    cholmod_factor* L = nullptr;
    cholmod_dense* b = nullptr;
    cholmod_dense* x = nullptr;
    cholmod_dense* y = nullptr; // solve2 workspace
    cholmod_dense* e = nullptr;
};

CholmodFactor::CholmodFactor(std::shared_ptr<const CholmodSymbolic> symbolic)
    : symbolic_(std::move(symbolic)), state_(std::make_unique<State>()) {
    start_common(state_->common);
    state_->L = cholmod_copy_factor(symbolic_->state_->L, &state_->common);
    if (state_->L == nullptr) {
        cholmod_finish(&state_->common);
        throw SolverError("CHOLMOD: out of memory copying the symbolic factor");
    }
}

CholmodFactor::~CholmodFactor() {
    cholmod_free_dense(&state_->b, &state_->common);
    cholmod_free_dense(&state_->x, &state_->common);
    cholmod_free_dense(&state_->y, &state_->common);
    cholmod_free_dense(&state_->e, &state_->common);
    cholmod_free_factor(&state_->L, &state_->common);
    cholmod_finish(&state_->common);
}

void CholmodFactor::factorize(const Eigen::SparseMatrix<double>& upper, const double* values) {
    cholmod_sparse a = view(upper);
    a.x = const_cast<double*>(values);
    const BlasGuard guard;
    const int ok = cholmod_factorize(&a, state_->L, &state_->common);
    if (!ok || state_->common.status == CHOLMOD_NOT_POSDEF || state_->L->minor < state_->L->n) {
        throw SolverError("CHOLMOD factorization failed (matrix not positive definite at column " +
                          std::to_string(state_->L->minor) + " of " + std::to_string(state_->L->n) +
                          ")");
    }
    if (state_->common.status < CHOLMOD_OK) {
        throw SolverError("CHOLMOD factorization failed (status " +
                          std::to_string(state_->common.status) + ")");
    }
}

void CholmodFactor::solve_in_place(Eigen::VectorXd& x) const {
    solve_columns_in_place(x.data(), x.size(), 1);
}

void CholmodFactor::solve_in_place(Eigen::MatrixXd& X) const {
    solve_columns_in_place(X.data(), X.rows(), X.cols());
}

void CholmodFactor::solve_columns_in_place(double* x, Eigen::Index rows,
                                           Eigen::Index columns) const {
    State& s = *state_;
    const auto n = static_cast<size_t>(s.L->n);
    const auto k = static_cast<size_t>(columns);
    if (static_cast<size_t>(rows) != n) {
        throw SolverError("CHOLMOD solve: right-hand side has the wrong length");
    }
    if (s.b != nullptr && s.b->ncol != k) {
        cholmod_free_dense(&s.b, &s.common);
    }
    if (s.b == nullptr) {
        s.b = cholmod_allocate_dense(n, k, n, CHOLMOD_REAL, &s.common);
        if (s.b == nullptr) {
            throw SolverError("CHOLMOD: out of memory allocating the solve workspace");
        }
    }
    std::memcpy(s.b->x, x, n * k * sizeof(double));
    const BlasGuard guard;
    if (!cholmod_solve2(CHOLMOD_A, s.L, s.b, nullptr, &s.x, nullptr, &s.y, &s.e, &s.common)) {
        throw SolverError("CHOLMOD solve failed (status " + std::to_string(s.common.status) + ")");
    }
    std::memcpy(x, s.x->x, n * k * sizeof(double));
}

} // namespace ramus::geometry
