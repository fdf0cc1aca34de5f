#pragma once
// The geometry module's one error approach: a small exception hierarchy (as pmp and
// geometry-central do). Every failure a caller can cause or meet — unreadable files, bad input,
// broken topology, a failed factorization — throws a subclass of geometry::Error whose what() is
// one line suitable for `ramus: error: <what()>`. Internal invariants use assert().
#include <stdexcept>
#include <string>

namespace ramus::geometry {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A file could not be opened, read or written, or is malformed/truncated.
class IoError : public Error {
public:
    using Error::Error;
};

/// The input is unusable: NaN/inf coordinates, indices out of range, no triangles, absurd sizes.
class InvalidInput : public Error {
public:
    using Error::Error;
};

/// The mesh's topology prevents the computation (e.g. non-manifold where a manifold is needed).
class TopologyError : public Error {
public:
    using Error::Error;
};

/// A linear solver or factorization failed (Eigen's info() != Success, non-finite result).
class SolverError : public Error {
public:
    using Error::Error;
};

} // namespace ramus::geometry
