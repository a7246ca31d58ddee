// A hand-written lexer and recursive-descent parser for .sym: one statement per line, so that
// every error can name the line and column it comes from.
#include "language/parser.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

namespace singc {
namespace {

struct Token {
  enum class Kind { identifier, number, symbol, string, newline, end };
  Kind kind;
  std::string text;
  double value = 0.0;
  SourceLocation location;
};

constexpr const char* kStatements =
    "mechanism, parameter, coordinate, angle, vector, matrix, constraint, singular, ground, "
    "link, revolute, prismatic, cylindrical, universal, spherical, free, robot, point, axis, "
    "input or output";

std::optional<ast::JointDecl::Kind> joint_kind(const std::string& word) {
  using K = ast::JointDecl::Kind;
  if (word == "revolute") return K::revolute;
  if (word == "prismatic") return K::prismatic;
  if (word == "cylindrical") return K::cylindrical;
  if (word == "universal") return K::universal;
  if (word == "spherical") return K::spherical;
  if (word == "free") return K::free;
  return std::nullopt;
}

// Deeply nested input must end in an error, not in a stack overflow.
constexpr int kMaxNesting = 200;

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  std::vector<Token> tokens() {
    std::vector<Token> out;
    while (true) {
      skip_blanks_and_comments();
      const SourceLocation at = here();
      if (pos_ >= text_.size()) {
        out.push_back({Token::Kind::end, "end of file", 0.0, at});
        return out;
      }
      const char c = text_[pos_];
      if (c == '\n') {
        advance();
        out.push_back({Token::Kind::newline, "end of line", 0.0, at});
      } else if (std::isdigit(static_cast<unsigned char>(c)) || (c == '.' && digit_at(pos_ + 1))) {
        out.push_back(number(at));
      } else if (c == '"') {
        out.push_back(string(at));
      } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
        out.push_back({Token::Kind::identifier, identifier(), 0.0, at});
      } else if (std::string_view("+-*/^()[],=.:").find(c) != std::string_view::npos) {
        advance();
        out.push_back({Token::Kind::symbol, std::string(1, c), 0.0, at});
      } else {
        throw CompileError(at, describe_character(c));
      }
    }
  }

 private:
  SourceLocation here() const { return {file_, line_, column_}; }

  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }

  void skip_blanks_and_comments() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') advance();
      } else if (c == ' ' || c == '\t' || c == '\r') {
        advance();
      } else {
        return;
      }
    }
  }

  bool digit_at(std::size_t i) const {
    return i < text_.size() && std::isdigit(static_cast<unsigned char>(text_[i]));
  }

  Token number(const SourceLocation& at) {
    const std::size_t start = pos_;
    while (digit_at(pos_)) advance();
    if (pos_ < text_.size() && text_[pos_] == '.') {
      advance();
      while (digit_at(pos_)) advance();
    }
    // An exponent only when digits follow, so that `2e` stays an error about `e`.
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      std::size_t look = pos_ + 1;
      if (look < text_.size() && (text_[look] == '+' || text_[look] == '-')) ++look;
      if (digit_at(look)) {
        while (pos_ < look) advance();
        while (digit_at(pos_)) advance();
      }
    }
    std::string spelled(text_.substr(start, pos_ - start));
    double value = 0.0;
    const auto [end, error] =
        std::from_chars(spelled.data(), spelled.data() + spelled.size(), value);
    if (error == std::errc::result_out_of_range || (error == std::errc() && !std::isfinite(value)))
      throw CompileError(at, "number '" + spelled + "' is out of range");
    if (error != std::errc() || end != spelled.data() + spelled.size())
      throw CompileError(at, "malformed number '" + spelled + "'");
    if (text_.substr(pos_, 3) == "deg" &&
        !(pos_ + 3 < text_.size() &&
          (std::isalnum(static_cast<unsigned char>(text_[pos_ + 3])) || text_[pos_ + 3] == '_'))) {
      for (int i = 0; i < 3; ++i) advance();
      spelled += "deg";
      value *= std::numbers::pi / 180.0;
    }
    return {Token::Kind::number, spelled, value, at};
  }

  /// `"..."` on one line, the quotes dropped (no escapes: a path needs none).
  Token string(const SourceLocation& at) {
    advance();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '"' && text_[pos_] != '\n') advance();
    if (pos_ >= text_.size() || text_[pos_] != '"')
      throw CompileError(at, "a string that does not end on its line (a closing '\"')");
    std::string value(text_.substr(start, pos_ - start));
    advance();
    return {Token::Kind::string, value, 0.0, at};
  }

  std::string identifier() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() &&
           (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
      advance();
    return std::string(text_.substr(start, pos_ - start));
  }

  static std::string describe_character(char c) {
    if (std::isprint(static_cast<unsigned char>(c)))
      return std::string("unexpected character '") + c + "'";
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
    return std::string("unexpected byte ") + hex;
  }

  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

class Parser {
 public:
  Parser(std::vector<Token> tokens, std::string_view text, const std::string& file)
      : tokens_(std::move(tokens)), text_(text) {
    mechanism_.file = file;
  }

  ast::Mechanism parse_file() {
    while (peek().kind != Token::Kind::end) {
      if (peek().kind == Token::Kind::newline) {
        next();
        continue;
      }
      statement();
    }
    return std::move(mechanism_);
  }

 private:
  const Token& peek() const { return tokens_[pos_]; }
  const Token& next() { return tokens_[pos_ == tokens_.size() - 1 ? pos_ : pos_++]; }
  bool at_symbol(char c) const { return peek().kind == Token::Kind::symbol && peek().text[0] == c; }

  [[noreturn]] void fail(const std::string& message) const {
    throw CompileError(peek().location, message);
  }
  std::string found() const {
    const Token& t = peek();
    if (t.kind == Token::Kind::newline || t.kind == Token::Kind::end) return t.text;
    if (t.kind == Token::Kind::string) return "\"" + t.text + "\"";
    return "'" + t.text + "'";
  }

  void expect_symbol(char c, const std::string& what) {
    if (!at_symbol(c)) fail("expected '" + std::string(1, c) + "' " + what + ", found " + found());
    next();
  }
  const Token& expect_identifier(const std::string& what) {
    if (peek().kind != Token::Kind::identifier) fail("expected " + what + ", found " + found());
    return next();
  }
  void expect_end_of_statement() {
    if (peek().kind != Token::Kind::newline && peek().kind != Token::Kind::end)
      fail("expected end of line, found " + found());
  }

  void statement() {
    const Token& keyword = expect_identifier("a statement (" + std::string(kStatements) + ")");
    const std::string& word = keyword.text;
    if (word == "mechanism") {
      mechanism_line(keyword.location);
    } else if (word == "parameter") {
      parameter();
    } else if (word == "coordinate") {
      quantities(ast::QuantityKind::coordinate);
    } else if (word == "angle") {
      quantities(ast::QuantityKind::angle);
    } else if (word == "vector" || word == "matrix") {
      definition(word == "vector" ? ast::DefinitionDecl::Kind::vector
                                  : ast::DefinitionDecl::Kind::matrix);
    } else if (word == "constraint") {
      constraint();
    } else if (word == "singular") {
      const Token& name = expect_identifier("the name of a matrix");
      mechanism_.singular.push_back({name.text, name.location});
    } else if (word == "input") {
      role_list(mechanism_.inputs);
    } else if (word == "output") {
      role_list(mechanism_.outputs);
    } else if (word == "ground" || word == "link") {
      link(word == "ground");
    } else if (const auto kind = joint_kind(word)) {
      joint(*kind);
    } else if (word == "robot") {
      if (peek().kind != Token::Kind::string)
        fail("expected the URDF file's path in quotes after 'robot', found " + found());
      mechanism_.robots.push_back({peek().text, peek().location});
      next();
    } else if ((word == "point" || word == "axis") && peek().kind == Token::Kind::identifier &&
               pos_ + 1 < tokens_.size() && tokens_[pos_ + 1].kind == Token::Kind::symbol &&
               tokens_[pos_ + 1].text == ".") {
      extra_point(word == "axis");
    } else {
      throw CompileError(keyword.location, "unknown statement '" + word + "' (expected " +
                                               std::string(kStatements) + ")");
    }
    expect_end_of_statement();
  }

  void mechanism_line(const SourceLocation& at) {
    if (!mechanism_.name.empty()) throw CompileError(at, "a second 'mechanism' line");
    const Token& name = expect_identifier("the mechanism's name");
    mechanism_.name = name.text;
    mechanism_.name_location = name.location;
  }

  void parameter() {
    const Token& name = expect_identifier("a parameter name");
    expect_symbol('=', "and a default value after the parameter name");
    mechanism_.parameters.push_back({name.text, name.location, expression()});
  }

  void quantities(ast::QuantityKind kind) {
    std::vector<const Token*> names{&expect_identifier("a name")};
    while (at_symbol(',')) {
      next();
      names.push_back(&expect_identifier("a name after ','"));
    }
    std::shared_ptr<const ast::Range> range;
    if (peek().kind == Token::Kind::identifier && peek().text == "in") {
      next();
      range = parse_range();
    } else if (kind == ast::QuantityKind::coordinate) {
      fail("expected 'in [lo, hi]' after the coordinate, found " + found());
    }
    for (const Token* name : names)
      mechanism_.quantities.push_back({name->text, name->location, kind, range});
  }

  std::shared_ptr<const ast::Range> parse_range() {
    auto range = std::make_shared<ast::Range>();
    range->location = peek().location;
    expect_symbol('[', "to open the range");
    range->lo = expression();
    expect_symbol(',', "between the range's bounds");
    range->hi = expression();
    expect_symbol(']', "to close the range");
    return range;
  }

  void definition(ast::DefinitionDecl::Kind kind) {
    const Token& name = expect_identifier(
        kind == ast::DefinitionDecl::Kind::vector ? "a vector name" : "a matrix name");
    expect_symbol('=', "after the name");
    mechanism_.definitions.push_back({kind, name.text, name.location, expression()});
  }

  void constraint() {
    ast::ConstraintDecl decl;
    decl.location = peek().location;
    const std::size_t first = pos_;
    decl.lhs = expression();
    expect_symbol('=', "between the two sides of the constraint");
    decl.rhs = expression();
    decl.text = source_text(first, pos_);
    mechanism_.constraints.push_back(std::move(decl));
  }

  void role_list(std::vector<ast::RoleDecl>& into) {
    into.push_back(role_item());
    while (at_symbol(',')) {
      next();
      into.push_back(role_item());
    }
  }

  /// `NAME`, or `rate(JOINT)`, `omega(LINK)`, `velocity(LINK.POINT)` for a linkage.
  ast::RoleDecl role_item() {
    const Token& first = expect_identifier(
        "a coordinate or angle name, rate(JOINT), "
        "omega(LINK), velocity(LINK.POINT) or twist(LINK)");
    ast::RoleDecl role{ast::RoleDecl::Kind::name, first.text, {}, first.location};
    if (!at_symbol('(')) return role;
    if (first.text == "rate") {
      role.kind = ast::RoleDecl::Kind::rate;
    } else if (first.text == "omega") {
      role.kind = ast::RoleDecl::Kind::omega;
    } else if (first.text == "velocity") {
      role.kind = ast::RoleDecl::Kind::velocity;
    } else if (first.text == "twist") {
      role.kind = ast::RoleDecl::Kind::twist;
    } else {
      throw CompileError(first.location, "unknown velocity '" + first.text +
                                             "(...)' (expected rate, omega, velocity or twist)");
    }
    next();
    if (role.kind == ast::RoleDecl::Kind::velocity) {
      const ast::PointRef point = point_ref();
      role.name = point.link;
      role.point = point.point;
    } else {
      role.name =
          expect_identifier(role.kind == ast::RoleDecl::Kind::rate ? "a joint name" : "a link name")
              .text;
    }
    expect_symbol(')', "to close '" + first.text + "('");
    return role;
  }

  /// `ground NAME: ITEM, ...` or `link NAME: ITEM, ...`, each item a point `P = (x, y[, z])`
  /// or an axis `axis A = (x, y[, z])`; or `link NAME: P, Q length L`, a binary link.
  void link(bool ground) {
    ast::LinkDecl decl;
    decl.ground = ground;
    const Token& name = expect_identifier(ground ? "the ground's name" : "the link's name");
    decl.name = name.text;
    decl.location = name.location;
    expect_symbol(':', "after the name, before the link's points");
    const Token& first = expect_identifier("a point name");
    if (!ground && at_symbol(',') && pos_ + 2 < tokens_.size() &&
        tokens_[pos_ + 1].kind == Token::Kind::identifier &&
        tokens_[pos_ + 2].kind == Token::Kind::identifier && tokens_[pos_ + 2].text == "length") {
      // A binary link: the first point at the origin, the second on the x axis.
      decl.binary = true;
      next();
      const Token& second = expect_identifier("a point name");
      next();  // `length`
      ast::PointDecl origin{first.text, first.location, {}};
      origin.coordinates.push_back(number_expr(0, first.location));
      origin.coordinates.push_back(number_expr(0, first.location));
      ast::PointDecl end{second.text, second.location, {}};
      end.coordinates.push_back(expression());
      end.coordinates.push_back(number_expr(0, second.location));
      decl.points.push_back(std::move(origin));
      decl.points.push_back(std::move(end));
    } else {
      link_item(first, decl);
      while (at_symbol(',')) {
        next();
        link_item(expect_identifier("a point name or 'axis' after ','"), decl);
      }
    }
    mechanism_.links.push_back(std::move(decl));
  }

  /// `P = (x, y[, z])`, or `axis A = (x, y[, z])` (`axis` followed by a name).
  void link_item(const Token& first, ast::LinkDecl& decl) {
    if (first.text == "axis" && peek().kind == Token::Kind::identifier) {
      const Token& name = next();
      expect_symbol('=', "after the axis's name (axis A = (x, y, z))");
      decl.axes.push_back({name.text, name.location, coordinates("the axis")});
      return;
    }
    expect_symbol('=', "after the point's name (P = (x, y) or P = (x, y, z))");
    decl.points.push_back({first.text, first.location, coordinates("the point")});
  }

  /// `point LINK.NAME = (x, y, z)` or `axis LINK.NAME = (x, y, z)`.
  void extra_point(bool axis) {
    ast::ExtraPointDecl decl;
    decl.where = point_ref(axis ? "LINK.AXIS" : "LINK.POINT");
    decl.axis = axis;
    expect_symbol('=', axis ? "after the axis's name (axis LINK.A = (x, y, z))"
                            : "after the point's name (point LINK.P = (x, y, z))");
    decl.coordinates = coordinates(axis ? "the axis" : "the point");
    mechanism_.extra_points.push_back(std::move(decl));
  }

  /// `(x, y)` or `(x, y, z)`.
  std::vector<ast::ExprPtr> coordinates(const std::string& what) {
    std::vector<ast::ExprPtr> out;
    expect_symbol('(', "to open " + what + "'s coordinates (x, y) or (x, y, z)");
    out.push_back(expression());
    while (at_symbol(',')) {
      if (out.size() == 3) fail(what + " has more than three coordinates");
      next();
      out.push_back(expression());
    }
    if (out.size() < 2) fail("expected ',' between " + what + "'s coordinates, found " + found());
    expect_symbol(')', "to close " + what + "'s coordinates");
    return out;
  }

  static ast::ExprPtr number_expr(double value, const SourceLocation& at) {
    auto e = std::make_unique<ast::Expr>();
    e->kind = ast::Expr::Kind::number;
    e->location = at;
    e->value = value;
    e->text = value == 0 ? "0" : "1";
    return e;
  }

  bool at_word(const char* word) const {
    return peek().kind == Token::Kind::identifier && peek().text == word;
  }

  /// A joint (see ast::JointDecl for the forms of each kind).
  void joint(ast::JointDecl::Kind kind) {
    using K = ast::JointDecl::Kind;
    ast::JointDecl decl;
    decl.kind = kind;
    const Token& name = expect_identifier("the joint's name");
    decl.name = name.text;
    decl.location = name.location;
    expect_symbol(':', "after the joint's name, before the two points it joins");
    decl.first = point_ref();
    expect_symbol(',', "between the joint's two points");
    decl.second = point_ref();
    switch (kind) {
      case K::revolute:
        if (at_word("about")) {
          next();
          decl.axes.push_back(axis());
        }
        decl.ranges.push_back(optional_range());
        if (at_symbol(','))
          fail("a revolute joint has one freedom, its angle, so one range; found " + found());
        break;
      case K::prismatic:
      case K::cylindrical:
        if (!at_word("along"))
          fail("expected 'along AXIS' after a " +
               std::string(kind == K::prismatic ? "prismatic" : "cylindrical") +
               " joint's points, found " + found());
        next();
        decl.axes.push_back(axis());
        if (!at_word("in")) fail("expected 'in [lo, hi]', the slide's range, found " + found());
        next();
        decl.ranges.push_back(parse_range());
        if (kind == K::cylindrical) {
          std::shared_ptr<const ast::Range> angle;
          if (at_word("angle")) {
            next();
            if (!at_word("in")) fail("expected 'in [lo, hi]' after 'angle', found " + found());
            next();
            angle = parse_range();
          }
          decl.ranges.push_back(angle);
        }
        break;
      case K::universal:
        if (!at_word("about"))
          fail("expected 'about AXIS, AXIS' after a universal joint's points, found " + found());
        next();
        decl.axes.push_back(axis());
        decl.ranges.push_back(optional_range());
        expect_symbol(',', "between a universal joint's two axes");
        decl.axes.push_back(axis());
        decl.ranges.push_back(optional_range());
        break;
      case K::spherical:
        if (at_word("in"))
          fail(
              "a spherical joint's freedoms cannot be limited: its three Euler angles cover "
              "every rotation, and a range on them would not bound the joint's motion (limit a "
              "revolute or universal joint instead)");
        break;
      case K::free:
        if (!at_word("position"))
          fail("expected 'position X, Y, Z in [lo, hi]' after a free joint's points, found " +
               found());
        next();
        decl.position = named_freedoms("position", true);
        if (!at_word("orientation"))
          fail("expected 'orientation PHI, THETA, PSI' after the position, found " + found());
        next();
        decl.orientation = named_freedoms("orientation", false);
        break;
    }
    mechanism_.joints.push_back(std::move(decl));
  }

  /// `(x, y[, z])` or `LINK.AXIS`.
  ast::AxisDecl axis() {
    ast::AxisDecl a;
    a.location = peek().location;
    if (at_symbol('(')) {
      a.components = coordinates("the axis");
    } else if (peek().kind == Token::Kind::identifier) {
      a.named = point_ref("LINK.AXIS");
    } else {
      fail("expected an axis, (x, y, z) or LINK.AXIS, found " + found());
    }
    return a;
  }

  /// `in [lo, hi]`, or nothing.
  std::shared_ptr<const ast::Range> optional_range() {
    if (!at_word("in")) return nullptr;
    next();
    return parse_range();
  }

  /// The three names of a free joint's position or orientation, each followed by its range or
  /// sharing the one after the names that follow it.
  ast::NamedFreedoms named_freedoms(const std::string& what, bool range_required) {
    ast::NamedFreedoms f;
    std::size_t pending = 0;  // names since the last range
    for (int k = 0; k < 3; ++k) {
      if (k > 0) expect_symbol(',', "between the " + what + "'s three names");
      const Token& t = expect_identifier("a name for the " + what);
      f.names.push_back(t.text);
      f.locations.push_back(t.location);
      f.ranges.push_back(nullptr);
      ++pending;
      if (const auto range = optional_range()) {
        for (std::size_t i = f.ranges.size() - pending; i < f.ranges.size(); ++i)
          f.ranges[i] = range;
        pending = 0;
      }
    }
    if (range_required && pending > 0)
      fail("expected 'in [lo, hi]', the " + what + "'s range, found " + found());
    return f;
  }

  /// `LINK.POINT`.
  ast::PointRef point_ref(const std::string& what = "LINK.POINT") {
    const Token& link = expect_identifier(what);
    expect_symbol('.', "between the link's and the " +
                           std::string(what == "LINK.POINT" ? "point's" : "axis's") + " names (" +
                           what + ")");
    const Token& point = expect_identifier(
        what == "LINK.POINT" ? std::string("a point name after '.'") : "an axis name after '.'");
    return {link.text, point.text, link.location};
  }

  // The text between two tokens as the user wrote it, on one line.
  std::string source_text(std::size_t first, std::size_t last) const {
    const SourceLocation& a = tokens_[first].location;
    const Token& end = tokens_[last];
    std::size_t line_start = 0;
    for (int line = 1; line < a.line; ++line) line_start = text_.find('\n', line_start) + 1;
    const std::size_t from = line_start + a.column - 1;
    std::size_t to = text_.find('\n', from);
    if (end.kind != Token::Kind::newline && end.kind != Token::Kind::end) {
      to = from + (end.location.column - a.column);
    }
    std::string s(text_.substr(from, to == std::string_view::npos ? to : to - from));
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    if (const auto hash = s.find('#'); hash != std::string::npos) {
      s.erase(hash);
      while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    }
    return s;
  }

  // Expression grammar (usual precedence, ^ binds tighter than unary minus and is right
  // associative): sum := product (('+'|'-') product)*, product := unary (('*'|'/') unary)*,
  // unary := ('-'|'+') unary | power, power := primary ('^' unary)?
  ast::ExprPtr expression() {
    Depth depth(*this);
    ast::ExprPtr left = product();
    while (at_symbol('+') || at_symbol('-')) {
      const Token& op = next();
      left = binary(op.text[0] == '+' ? ast::Expr::Kind::add : ast::Expr::Kind::subtract,
                    op.location, std::move(left), product());
    }
    return left;
  }

  ast::ExprPtr product() {
    ast::ExprPtr left = unary();
    while (at_symbol('*') || at_symbol('/')) {
      const Token& op = next();
      left = binary(op.text[0] == '*' ? ast::Expr::Kind::multiply : ast::Expr::Kind::divide,
                    op.location, std::move(left), unary());
    }
    return left;
  }

  ast::ExprPtr unary() {
    Depth depth(*this);
    if (at_symbol('-') || at_symbol('+')) {
      const Token& op = next();
      ast::ExprPtr operand = unary();
      if (op.text[0] == '+') return operand;
      auto e = std::make_unique<ast::Expr>();
      e->kind = ast::Expr::Kind::negate;
      e->location = op.location;
      e->operands.push_back(std::move(operand));
      return e;
    }
    ast::ExprPtr base = primary();
    if (at_symbol('^')) {
      const Token& op = next();
      return binary(ast::Expr::Kind::power, op.location, std::move(base), unary());
    }
    return base;
  }

  ast::ExprPtr primary() {
    const Token& t = peek();
    auto e = std::make_unique<ast::Expr>();
    e->location = t.location;
    if (t.kind == Token::Kind::number) {
      e->kind = ast::Expr::Kind::number;
      e->value = t.value;
      e->text = t.text;
      next();
      return e;
    }
    if (t.kind == Token::Kind::identifier) {
      e->text = t.text;
      next();
      if (!at_symbol('(')) {
        e->kind = ast::Expr::Kind::name;
        return e;
      }
      next();
      e->kind = ast::Expr::Kind::call;
      e->operands.push_back(expression());
      while (at_symbol(',')) {
        next();
        e->operands.push_back(expression());
      }
      expect_symbol(')', "to close the call of '" + e->text + "'");
      return e;
    }
    if (at_symbol('(')) {
      next();
      ast::ExprPtr inner = expression();
      if (at_symbol(',')) {
        e->kind = ast::Expr::Kind::tuple;
        e->operands.push_back(std::move(inner));
        while (at_symbol(',')) {
          next();
          e->operands.push_back(expression());
        }
        expect_symbol(')', "to close the tuple");
        return e;
      }
      expect_symbol(')', "to close '('");
      // A parenthesised group is pointed at by its opening parenthesis.
      inner->location = e->location;
      return inner;
    }
    fail("expected a number, a name or '(', found " + found());
  }

  static ast::ExprPtr binary(ast::Expr::Kind kind, const SourceLocation& at, ast::ExprPtr l,
                             ast::ExprPtr r) {
    auto e = std::make_unique<ast::Expr>();
    e->kind = kind;
    e->location = at;
    e->operands.push_back(std::move(l));
    e->operands.push_back(std::move(r));
    return e;
  }

  // Counts recursion so that pathological nesting is an error message.
  struct Depth {
    explicit Depth(Parser& p) : parser(p) {
      if (++parser.depth_ > kMaxNesting)
        parser.fail("expression nested more than " + std::to_string(kMaxNesting) + " deep");
    }
    ~Depth() { --parser.depth_; }
    Depth(const Depth&) = delete;
    Depth& operator=(const Depth&) = delete;
    Parser& parser;
  };

  std::vector<Token> tokens_;
  std::string_view text_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  ast::Mechanism mechanism_;
};

}  // namespace

ast::Mechanism parse(std::string_view text, const std::string& file) {
  return Parser(Lexer(text, file).tokens(), text, file).parse_file();
}

}  // namespace singc
