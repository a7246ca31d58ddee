// Vectors and matrices in .sym expressions (spatial mechanisms): a value is a GiNaC expression
// (a number) or a GiNaC matrix (a vector is a column, n x 1), and every operation checks the
// shapes, so that a mismatch is an error at the operator rather than a GiNaC exception.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "singc/diagnostic.hpp"

namespace singc::algebra {

using GiNaC::ex;

/// rows x cols of a value; a number has 0 x 0.
struct Shape {
  unsigned rows = 0, cols = 0;
  bool is_number() const { return rows == 0; }
  bool is_vector() const { return cols == 1; }
  bool operator==(const Shape&) const = default;
};

Shape shape_of(const ex& value);

/// "a number", "a 3-vector", "a 3x3 matrix": for messages.
std::string describe(Shape shape);

/// Throws unless `value` is a number: `what` names the place ("a parameter's default").
void require_number(const ex& value, const SourceLocation& at, const std::string& what);

/// The entries of a value in row-major order; a number is its one entry.
std::vector<ex> entries(const ex& value);

ex negate(const ex& a);
/// a + b, or a - b when `subtract`; the shapes must agree.
ex add(const ex& a, const ex& b, bool subtract, const SourceLocation& at);
/// Numbers scale anything; matrices multiply when the inner sizes agree (a matrix times a
/// vector is a vector). Two vectors do not multiply: dot() and cross() say which product.
ex multiply(const ex& a, const ex& b, const SourceLocation& at);
/// a / b for a number b.
ex divide(const ex& a, const ex& b, const SourceLocation& at);

/// `(a, b, ...)`: a column of numbers, with each vector among the parts spliced in, so that
/// `(l, cross(a, l))` is the 6-vector of a line's Plücker coordinates.
ex tuple(const std::vector<ex>& parts, const std::vector<SourceLocation>& at);

/// The named functions on vectors and matrices: dot, cross, rows, columns, transpose.
bool is_function(const std::string& name);
ex apply(const std::string& name, const std::vector<ex>& args,
         const std::vector<SourceLocation>& at, const SourceLocation& call);

/// The rotation by an angle about x, y or z (axis 'x', 'y', 'z') given its cosine and sine.
ex rotation(char axis, const ex& cosine, const ex& sine);

}  // namespace singc::algebra
