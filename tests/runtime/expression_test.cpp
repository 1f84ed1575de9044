// Compiled expressions with host-bound names: compiled once against the names a host binds, evaluated
// against the host's current values; the same values as a session running the same text; unknown names
// and non-finite values are errors; no allocation on the success path (alloc_counter.cpp).
#include "versor/runtime/expression.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>
#include <versor/cga.hpp>

#include "alloc_counter.hpp"
#include "support.hpp"
#include "versor/runtime/binding.hpp"
#include "versor/runtime/evaluator.hpp"
#include "versor/runtime/format.hpp"

namespace {
using namespace versor::runtime;
using namespace versor::test;
namespace cga = versor::cga;

constexpr std::array<std::string_view, 4> kNames{"ball.speed", "wall.gain", "ball", "listener"};

Expression compiled(std::string_view src, std::span<const std::string_view> names = kNames,
                    const FunctionSet& functions = FunctionSet::builtins()) {
  Result<Expression> e = Expression::compile(src, names, AlgebraId::cga, functions);
  EXPECT_TRUE(e.ok()) << (e ? "" : format_error(src, e.error()));
  if (!e) std::abort();
  return std::move(e).value();
}
Error compile_error(std::string_view src, std::span<const std::string_view> names = kNames) {
  Result<Expression> e = Expression::compile(src, names);
  EXPECT_FALSE(e.ok()) << src;
  return e ? Error{} : e.error();
}

// The host's current values, slot k for kNames[k].
struct Host {
  double speed = 3, gain = 0.5;
  cga::Pnt ball = cga::point(1, 2, 0), listener = cga::point(0, 0, 0);
  std::array<Value, 4> values() const {
    return {Value::scalar(speed), Value::scalar(gain), Value::from(ball), Value::from(listener)};
  }
};

TEST(Expression, EvaluatesAgainstTheHostsCurrentValues) {
  Expression e = compiled("ball.speed * 2 + wall.gain");
  Host host;
  EXPECT_TRUE(number(*e.evaluate(host.values()), 6.5));
  for (int frame = 0; frame < 10; ++frame) {
    host.speed = 0.25 * frame;
    host.gain = 1.0 / (frame + 1);
    const Result<double> v = e.evaluate_number(host.values());
    ASSERT_TRUE(v.ok());
    EXPECT_EQ(*v, host.speed * 2 + host.gain);
  }
  // An entity's name is its current element.
  Expression pair = compiled("ball ^ listener");
  EXPECT_TRUE(same(*pair.evaluate(host.values()), host.ball ^ host.listener));
  host.ball = cga::point(-1, 0, 4);
  EXPECT_TRUE(same(*pair.evaluate(host.values()), host.ball ^ host.listener));
  Expression turned = compiled("Round::center(spin(ball, rot(0, 0, 1, pi / 2)))");
  EXPECT_TRUE(same(*turned.evaluate(host.values()), cga::point(0, -1, 4), 1e-14));
  EXPECT_TRUE(e.reads(0) && e.reads(1) && !e.reads(2) && !e.reads(3));
  EXPECT_TRUE(!pair.reads(0) && pair.reads(2) && pair.reads(3));
}

TEST(Expression, GivesTheSessionsValues) {
  Host host;
  host.listener = cga::point(0.5, -1, 2);
  const auto values = host.values();
  Session s;
  for (std::size_t k = 0; k < kNames.size(); ++k) s.set(kNames[k], values[k]);
  for (const char* src : {
           "ball.speed * 2 + wall.gain",
           "-ball.speed / (1 + wall.gain) - ~(ball ^ listener) * 3",
           "t = ball.speed * wall.gain; u = t * t + 1; u / t",
           "Round::radius(Round::circle(ball, listener, point(0, 0, 1)))",
           "meet(dls(0, 0, 0, ball.speed), dls(1, 0, 0, ball.speed))",
           "e1 ^ e2 * e3 <= ball + listener - I % E",
           "sqrt(ball.speed * ball.speed + wall.gain) * (2 * pi)",
           "Hyperbolic::distance(point(0.2, 0, 0), point(0, wall.gain, 0)) + ball <= ni",
           "!(ball - listener + 2) * exp(biv(0, 0, wall.gain))",
       }) {
    Expression e = compiled(src);
    const Result<Value> got = e.evaluate(values), want = s.run(src);
    ASSERT_TRUE(want.ok()) << src << ": " << format_error(src, want.error());
    ASSERT_TRUE(got.ok()) << src << ": " << format_error(src, got.error());
    EXPECT_EQ(*got, *want) << src << "\n  compiled: " << to_text(*got) << "\n  session:  " << to_text(*want);
  }
}

// Numbers take a short path past the blade tables: the same bits as C++'s arithmetic (a division as the
// product by the inverse, as for a multivector), a scalar on the scalar blade, and the same errors.
TEST(Expression, NumbersGiveCppsArithmetic) {
  constexpr std::array<std::string_view, 2> names{"x", "y"};
  Expression sum = compiled("x * y + x / y - y", names), products = compiled("(x ^ y) - (x <= y) + x % y", names);
  Expression ratio = compiled("x / y", names);
  for (const double x : {3.0, -0.1, 1e-300, 7.25})
    for (const double y : {0.3, -2.0, 1e10}) {
      const std::array<Value, 2> v{Value::scalar(x), Value::scalar(y)};
      const Result<Value> s = sum.evaluate(v), p = products.evaluate(v);
      ASSERT_TRUE(s.ok() && p.ok());
      EXPECT_EQ(s->get(0), x * y + x * (1 / y) - y);
      EXPECT_EQ(s->set, 1u);
      EXPECT_EQ(s->type, Value::scalar(1).type);
      EXPECT_EQ(p->get(0), 0.0);
      // a number plus a vector's zero part takes the blade path: the same number
      const Result<Value> mixed = compiled("x / y + (e1 - e1)", names).evaluate(v);
      ASSERT_TRUE(mixed.ok());
      EXPECT_EQ(mixed->get(0), ratio.evaluate(v)->get(0));
    }
  const std::array<Value, 2> zero{Value::scalar(1), Value::scalar(0)};
  const Result<Value> by_zero = ratio.evaluate(zero);
  ASSERT_FALSE(by_zero.ok());
  EXPECT_NE(by_zero.error().message.find("division by 0"), std::string::npos) << by_zero.error().message;
  const std::array<Value, 2> huge{Value::scalar(1e300), Value::scalar(1e300)};
  const Result<Value> overflow = compiled("x * y", names).evaluate(huge);
  ASSERT_FALSE(overflow.ok());
  EXPECT_NE(overflow.error().message.find("not finite"), std::string::npos) << overflow.error().message;
}

TEST(Expression, UnknownNamesAreCompileTimeErrorsWithTheNearestSuggestion) {
  {
    const Error e = compile_error("ball.sped * 2");
    EXPECT_EQ(e.message, "unknown name 'ball.sped' (did you mean 'ball.speed'?)");
    ASSERT_TRUE(e.where.has_value());
    EXPECT_EQ(e.where->offset, 0u);
    EXPECT_EQ(e.where->length, 9u);
  }
  EXPECT_EQ(compile_error("wall.gian + 1").message, "unknown name 'wall.gian' (did you mean 'wall.gain'?)");
  EXPECT_EQ(compile_error("t = 2; t + tt").message, "unknown name 'tt'");  // too short to guess
  EXPECT_EQ(compile_error("x = 2; ball.speed * xx_").message, "unknown name 'xx_'");
  EXPECT_EQ(compile_error("Round::centre(ball)").message,
            "unknown function 'Round::centre' (did you mean 'Round::center'?)");
  EXPECT_EQ(compile_error("point * 2").message, "'point' is a function: call it, as point(...)");
  // A local is known only after its statement.
  EXPECT_EQ(compile_error("y = t; t = 1; y").message.rfind("unknown name 't'", 0), 0u);
  // The host sets the bound names; constants and functions are not assigned either.
  EXPECT_EQ(compile_error("ball.speed = 2; ball.speed").message,
            "cannot assign to the bound name 'ball.speed': the host sets it");
  EXPECT_EQ(compile_error("pi = 3").message, "cannot assign to the constant 'pi'");
  // Errors of constants are found at compile time (the constant operators are folded).
  const Error folded = compile_error("ball.speed + 1 / (2 - 2)");
  EXPECT_EQ(folded.message, "division by a non-invertible value: division by 0");
  EXPECT_EQ(folded.where->offset, 15u);
  EXPECT_EQ(compile_error("1 +").message, "expected an operand after '+', found end of input");
}

TEST(Expression, BoundNamesMustBeNamesOnce) {
  const auto bad = [](std::initializer_list<std::string_view> names) {
    const std::vector<std::string_view> v(names);
    const Result<Expression> e = Expression::compile("1", v);
    EXPECT_FALSE(e.ok());
    EXPECT_FALSE(e ? false : e.error().where.has_value());  // about the names, not the source
    return e ? std::string() : e.error().message;
  };
  EXPECT_EQ(bad({"ball speed"}), "the bound name 'ball speed' is not a name of the language");
  EXPECT_EQ(bad({"ball."}), "the bound name 'ball.' is not a name of the language");
  EXPECT_EQ(bad({"2x"}), "the bound name '2x' is not a name of the language");
  EXPECT_EQ(bad({"pi"}), "the bound name 'pi' is a constant of the language");
  EXPECT_EQ(bad({"a", "b", "a"}), "the name 'a' is bound twice");
}

TEST(Expression, NonFiniteValuesAndResultsAreErrors) {
  Expression e = compiled("wall.gain + ball.speed * 1e300");
  Host host;
  host.speed = std::numeric_limits<double>::quiet_NaN();
  {
    const Result<Value> r = e.evaluate(host.values());
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, "the value of 'ball.speed' is not finite");
    EXPECT_EQ(r.error().where->offset, 12u);  // its first use
  }
  host.speed = 1e10;  // finite, but the product overflows
  {
    const Result<Value> r = e.evaluate(host.values());
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, "the result of '*' is not finite (overflow)");
    EXPECT_EQ(r.error().where->offset, 23u);
  }
  host.speed = 1;
  EXPECT_TRUE(e.evaluate(host.values()).ok());  // and it recovers
  Expression inverse = compiled("1 / wall.gain");
  host.gain = 0;
  EXPECT_EQ(inverse.evaluate(host.values()).error().message, "division by a non-invertible value: division by 0");
  Expression log = compiled("log(wall.gain)");
  EXPECT_EQ(log.evaluate(host.values()).error().message, "log: the log of a non-positive number");
  // A bound value that is not finite is an error even when returned as it is.
  host.gain = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(compiled("wall.gain").evaluate(host.values()).ok());
  // The wrong number of values, and a value that is not a number.
  EXPECT_EQ(e.evaluate(std::span<const Value>(host.values()).first(2)).error().message,
            "the expression binds 4 names; given 2 values");
  EXPECT_EQ(compiled("ball").evaluate_number(Host{}.values()).error().message, "the value is a Pnt, not a number");
}

TEST(Expression, CallsAHostsFunctionsWithItsCurrentState) {
  struct Listener {
    double x = 0, y = 0;
  } listener;
  FunctionSet set;
  set.add("azimuth", "the azimuth of p seen from the listener",
          {overload([&listener](const cga::Pnt& p) { return std::atan2(p[1] - listener.y, p[0] - listener.x); })});
  Expression e = compiled("azimuth(ball) * 180 / pi", kNames, set);
  Host host;
  host.ball = cga::point(0, 1, 0);
  EXPECT_TRUE(number(*e.evaluate(host.values()), 90, 1e-13));
  listener.x = 1;
  EXPECT_TRUE(number(*e.evaluate(host.values()), 135, 1e-13));
  EXPECT_EQ(compile_error("azimuth(ball)").message, "unknown function 'azimuth'");  // not a built-in
}

TEST(Expression, CopiesEvaluateIndependently) {
  Expression a = compiled("t = ball.speed + 1; t * t");
  Expression b = a;
  Host host;
  EXPECT_TRUE(number(*a.evaluate(host.values()), 16));
  host.speed = 1;
  EXPECT_TRUE(number(*b.evaluate(host.values()), 4));
  EXPECT_TRUE(number(*a.evaluate(host.values()), 4));
  EXPECT_EQ(b.source(), "t = ball.speed + 1; t * t");
}

TEST(Expression, InG3) {
  const std::array<std::string_view, 1> names{"v"};
  Result<Expression> e = Expression::compile("spin(v, rot(0, 0, 1, pi / 2))", names, AlgebraId::g3);
  ASSERT_TRUE(e.ok());
  const std::array<Value, 1> values{Value::from(versor::ga::MV<versor::ga::G3, versor::ga::G3::named[1].set>(1, 0, 0))};
  const Result<Value> v = e->evaluate(values);
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(v->algebra, AlgebraId::g3);
  EXPECT_NEAR(v->get(2), 1, 1e-15);
  EXPECT_EQ(Expression::compile("no", names, AlgebraId::g3).error().message,
            "'no' is a constant of CGA; the session's algebra is G3");
}

// The success path allocates nothing: not an Expression's evaluation (calls and host functions
// included), nor a session's repeated run.
TEST(Expression, NoAllocationOnTheSuccessPath) {
  double listener_x = 0;
  FunctionSet set;
  set.add("azimuth", "", {overload([&listener_x](const cga::Pnt& p) { return std::atan2(p[1], p[0] - listener_x); })});
  std::vector<Expression> expressions;
  for (const char* src : {"ball.speed * 2 + wall.gain", "sqrt(ball.speed * ball.speed + wall.gain) * (2 * pi)",
                          "Round::radius(Round::circle(ball, listener, point(0, 0, 1)))",
                          "t = azimuth(ball); -t / (1 + wall.gain) + !(ball - listener + 2) <= e1",
                          "meet(dls(0, 0, 0, ball.speed), dls(1, 0, 0, ball.speed))", "ball"})
    expressions.push_back(compiled(src, kNames, set));
  Host host;
  std::array<Value, 4> values = host.values();
  double sum = 0;
  const std::size_t before = allocations();
  for (int frame = 0; frame < 200; ++frame) {
    values[0] = Value::scalar(1 + 0.01 * frame);  // the host updates its values in place
    values[2] = Value::from(cga::point(1, 0.01 * frame, 0));
    listener_x = 0.001 * frame;
    for (Expression& e : expressions) {
      const Result<Value> v = e.evaluate(values);
      if (!v) ADD_FAILURE() << format_error(e.source(), v.error());
      sum += v ? v->get(0) : 0;
    }
  }
  EXPECT_EQ(allocations() - before, 0u);
  EXPECT_TRUE(std::isfinite(sum));
  // The counter counts: a failing evaluation builds its message.
  const std::size_t failing = allocations();
  EXPECT_FALSE(compiled("1 / (wall.gain - wall.gain) + 0 * ball.speed").evaluate(values).ok());
  EXPECT_GT(allocations(), failing);

  Session s;
  for (const char* src : {"point(-1, 2, 3) ^ point(0, 1, 0) ^ ni",
                          "a = 2; b = a * e1; Round::center(point(1,0,0)^point(0,1,0)^point(-1,0,0)) + b"}) {
    ASSERT_TRUE(s.run(src).ok());  // warm-up: the session's buffers grow to the program's size
    const std::size_t start = allocations();
    for (int k = 0; k < 50; ++k) ASSERT_TRUE(s.run(src).ok());
    EXPECT_EQ(allocations() - start, 0u) << src;
  }
}

}  // namespace
