// Shape-checked arithmetic on the numbers, vectors and matrices of .sym expressions; every
// result entry is expanded, so that later passes see polynomials.
#include "language/vector_algebra.hpp"

#include <functional>

namespace singc::algebra {
namespace {

using GiNaC::matrix;

const matrix& as_matrix(const ex& value) {
  return GiNaC::ex_to<matrix>(value);
}

/// A matrix with the given entries (row-major), each expanded.
ex make_matrix(unsigned rows, unsigned cols, const std::vector<ex>& values) {
  matrix m(rows, cols);
  for (unsigned i = 0; i < rows; ++i)
    for (unsigned j = 0; j < cols; ++j) m(i, j) = values[i * cols + j].expand();
  return m;
}

ex entrywise(const ex& value, const std::function<ex(const ex&)>& f) {
  const Shape s = shape_of(value);
  if (s.is_number()) return f(value).expand();
  std::vector<ex> out;
  for (const ex& e : entries(value)) out.push_back(f(e));
  return make_matrix(s.rows, s.cols, out);
}

[[noreturn]] void mismatch(const SourceLocation& at, const std::string& what, Shape a, Shape b) {
  throw CompileError(at, what + " of " + describe(a) + " and " + describe(b));
}

void require_vector(const ex& v, unsigned size, const SourceLocation& at, const std::string& what) {
  const Shape s = shape_of(v);
  if (!s.is_vector() || (size != 0 && s.rows != size))
    throw CompileError(at, what + " must be " +
                               (size ? "a " + std::to_string(size) + "-vector" : "a vector") +
                               ", not " + describe(s));
}

ex dot(const ex& a, const ex& b, const std::vector<SourceLocation>& at) {
  require_vector(a, 0, at[0], "dot()'s first argument");
  require_vector(b, 0, at[1], "dot()'s second argument");
  if (shape_of(a) != shape_of(b)) mismatch(at[0], "dot()", shape_of(a), shape_of(b));
  ex sum = 0;
  const std::vector<ex> x = entries(a), y = entries(b);
  for (std::size_t i = 0; i < x.size(); ++i) sum += x[i] * y[i];
  return sum.expand();
}

ex cross(const ex& a, const ex& b, const std::vector<SourceLocation>& at) {
  require_vector(a, 3, at[0], "cross()'s first argument");
  require_vector(b, 3, at[1], "cross()'s second argument");
  const std::vector<ex> x = entries(a), y = entries(b);
  return make_matrix(
      3, 1, {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]});
}

/// rows(v1, ..., vm) or, transposed, columns(v1, ..., vn): vectors of one size side by side.
ex stack(const std::vector<ex>& args, const std::vector<SourceLocation>& at, bool as_rows) {
  const char* what = as_rows ? "rows()" : "columns()";
  if (args.empty())
    throw CompileError(at.empty() ? SourceLocation{} : at[0], std::string(what) + " of nothing");
  for (std::size_t k = 0; k < args.size(); ++k) {
    require_vector(args[k], 0, at[k], std::string("each argument of ") + what);
    if (shape_of(args[k]) != shape_of(args[0]))
      mismatch(at[k], std::string(what) + " needs vectors of one size, not", shape_of(args[0]),
               shape_of(args[k]));
  }
  const unsigned count = unsigned(args.size()), size = shape_of(args[0]).rows;
  std::vector<ex> values(count * size);
  for (unsigned k = 0; k < count; ++k) {
    const std::vector<ex> v = entries(args[k]);
    for (unsigned i = 0; i < size; ++i) values[as_rows ? k * size + i : i * count + k] = v[i];
  }
  return as_rows ? make_matrix(count, size, values) : make_matrix(size, count, values);
}

}  // namespace

Shape shape_of(const ex& value) {
  if (!GiNaC::is_a<matrix>(value)) return {};
  return {as_matrix(value).rows(), as_matrix(value).cols()};
}

std::string describe(Shape shape) {
  if (shape.is_number()) return "a number";
  if (shape.is_vector()) return "a " + std::to_string(shape.rows) + "-vector";
  return "a " + std::to_string(shape.rows) + "x" + std::to_string(shape.cols) + " matrix";
}

void require_number(const ex& value, const SourceLocation& at, const std::string& what) {
  const Shape s = shape_of(value);
  if (!s.is_number()) throw CompileError(at, what + " must be a number, not " + describe(s));
}

std::vector<ex> entries(const ex& value) {
  const Shape s = shape_of(value);
  if (s.is_number()) return {value};
  std::vector<ex> out;
  for (unsigned i = 0; i < s.rows; ++i)
    for (unsigned j = 0; j < s.cols; ++j) out.push_back(as_matrix(value)(i, j));
  return out;
}

ex negate(const ex& a) {
  return entrywise(a, [](const ex& e) { return -e; });
}

ex add(const ex& a, const ex& b, bool subtract, const SourceLocation& at) {
  const Shape sa = shape_of(a), sb = shape_of(b);
  if (sa != sb) mismatch(at, subtract ? "a difference" : "a sum", sa, sb);
  if (sa.is_number()) return subtract ? a - b : a + b;
  const std::vector<ex> x = entries(a), y = entries(b);
  std::vector<ex> out;
  for (std::size_t i = 0; i < x.size(); ++i) out.push_back(subtract ? x[i] - y[i] : x[i] + y[i]);
  return make_matrix(sa.rows, sa.cols, out);
}

ex multiply(const ex& a, const ex& b, const SourceLocation& at) {
  const Shape sa = shape_of(a), sb = shape_of(b);
  if (sa.is_number() && sb.is_number()) return a * b;
  if (sa.is_number()) return entrywise(b, [&](const ex& e) { return a * e; });
  if (sb.is_number()) return entrywise(a, [&](const ex& e) { return e * b; });
  if (sa.is_vector() && sb.is_vector())
    throw CompileError(at, "a product of two vectors: write dot(u, v) or cross(u, v)");
  if (sa.cols != sb.rows) mismatch(at, "a product", sa, sb);
  std::vector<ex> out(sa.rows * sb.cols, ex(0));
  for (unsigned i = 0; i < sa.rows; ++i)
    for (unsigned j = 0; j < sb.cols; ++j)
      for (unsigned k = 0; k < sa.cols; ++k)
        out[i * sb.cols + j] += as_matrix(a)(i, k) * as_matrix(b)(k, j);
  if (sa.rows == 1 && sb.cols == 1) return out[0].expand();
  return make_matrix(sa.rows, sb.cols, out);
}

ex divide(const ex& a, const ex& b, const SourceLocation& at) {
  require_number(b, at, "a divisor");
  return entrywise(a, [&](const ex& e) { return e / b; });
}

ex tuple(const std::vector<ex>& parts, const std::vector<SourceLocation>& at) {
  std::vector<ex> values;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const Shape s = shape_of(parts[k]);
    if (!s.is_number() && !s.is_vector())
      throw CompileError(at[k], "a tuple holds numbers and vectors, not " + describe(s));
    for (const ex& e : entries(parts[k])) values.push_back(e);
  }
  return make_matrix(unsigned(values.size()), 1, values);
}

bool is_function(const std::string& name) {
  return name == "dot" || name == "cross" || name == "rows" || name == "columns" ||
         name == "transpose";
}

ex apply(const std::string& name, const std::vector<ex>& args,
         const std::vector<SourceLocation>& at, const SourceLocation& call) {
  const std::size_t wanted = name == "transpose" ? 1 : name == "dot" || name == "cross" ? 2 : 0;
  if (wanted != 0 && args.size() != wanted)
    throw CompileError(call, "'" + name + "' takes " + std::to_string(wanted) + " argument" +
                                 (wanted == 1 ? "" : "s") + ", given " +
                                 std::to_string(args.size()));
  if (name == "dot") return dot(args[0], args[1], at);
  if (name == "cross") return cross(args[0], args[1], at);
  if (name == "transpose") {
    const Shape s = shape_of(args[0]);
    if (s.is_number()) throw CompileError(at[0], "transpose() of a number");
    return as_matrix(args[0]).transpose();
  }
  return stack(args, at, name == "rows");
}

ex rotation(char axis, const ex& c, const ex& s) {
  switch (axis) {
    case 'x':
      return make_matrix(3, 3, {1, 0, 0, 0, c, -s, 0, s, c});
    case 'y':
      return make_matrix(3, 3, {c, 0, s, 0, 1, 0, -s, 0, c});
    default:
      return make_matrix(3, 3, {c, -s, 0, s, c, 0, 0, 0, 1});
  }
}

}  // namespace singc::algebra
