// The syntax tree of a .sym file, exactly as written: names are not resolved yet, and every node
// keeps its source location so that later passes can point at the offending text.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "singc/diagnostic.hpp"

namespace singc::ast {

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

struct Expr {
  enum class Kind { number, name, negate, add, subtract, multiply, divide, power, call };
  Kind kind;
  SourceLocation location;
  double value = 0.0;             // number (already in radians when written with `deg`)
  std::string text;               // name, or function name of a call, or the number as written
  std::vector<ExprPtr> operands;  // children, left to right
};

/// `[lo, hi]`, shared by every name of a declaration list.
struct Range {
  ExprPtr lo, hi;
  SourceLocation location;
};

struct ParameterDecl {
  std::string name;
  SourceLocation location;
  ExprPtr value;
};

enum class QuantityKind { coordinate, angle };

struct QuantityDecl {
  std::string name;
  SourceLocation location;
  QuantityKind kind;
  std::shared_ptr<const Range> range;  // null: none written (angles default to the circle)
};

struct ConstraintDecl {
  ExprPtr lhs, rhs;
  SourceLocation location;
  std::string text;  // the equation as written, for comments and --emit-equations
};

/// One name of an `input` or `output` list.
struct RoleDecl {
  std::string name;
  SourceLocation location;
};

struct Mechanism {
  std::string file;
  std::string name;  // empty when there is no `mechanism` line
  SourceLocation name_location;
  std::vector<ParameterDecl> parameters;
  std::vector<QuantityDecl> quantities;
  std::vector<ConstraintDecl> constraints;
  std::vector<RoleDecl> inputs, outputs;
};

}  // namespace singc::ast
