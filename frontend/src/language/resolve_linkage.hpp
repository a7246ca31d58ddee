// Pass 2 for links and joints (resolve_linkage.cpp), and what it shares with the rest of the
// resolver (resolve.cpp): the file's namespaces (links', everything else's), and the lowering of
// constant expressions in the parameters.
#pragma once

#include <string>
#include <utility>

#include "language/ast.hpp"
#include "linkage/linkage.hpp"

namespace singc {

enum class NameKind { parameter, coordinate, angle, link, joint, freedom, value };

struct NameInfo {
  NameKind kind;
  int index;  // into parameters, quantities, links, joints or the values of definitions
};

/// What resolving links and joints takes from the resolver.
class ResolverContext {
 public:
  /// Declares a name (a link's in the links' namespace); a reserved word or a second
  /// declaration in one namespace is a CompileError.
  virtual void declare_name(const std::string& name, const SourceLocation& at, NameInfo info) = 0;
  /// The declaration of a name other than a link's, or null.
  virtual const NameInfo* find_name(const std::string& name) const = 0;
  /// The declaration of a link, or null: links have a namespace of their own, as in URDF.
  virtual const NameInfo* find_link(const std::string& name) const = 0;
  /// A constant expression (numbers and parameters), checked to be a real number.
  virtual GiNaC::ex constant(const ast::Expr& e, const std::string& what) = 0;
  /// A constant's value at the parameters' defaults.
  virtual double evaluate(const GiNaC::ex& e, const SourceLocation& at,
                          const std::string& what) const = 0;
  /// A range's bounds, which must not be empty at the parameters' defaults.
  virtual std::pair<GiNaC::ex, GiNaC::ex> range(const ast::Range& r, const std::string& name) = 0;

 protected:
  ~ResolverContext() = default;
};

/// Both forms' rule for roles: inputs and outputs together, or neither (a file for its
/// configuration space only). Throws CompileError at the file's start otherwise.
void check_roles_named(const ast::Mechanism& ast);

/// The links, joints and velocities of a file of links and joints (ast.is_linkage()), the
/// linkage planar or spatial by its points. Throws CompileError at the first bad declaration.
linkage::Linkage resolve_linkage(const ast::Mechanism& ast, ResolverContext& context);

}  // namespace singc
