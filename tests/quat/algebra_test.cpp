// Algebra of quaternions (essay §1-2): properties over seeded random inputs.
// Tolerance: inputs have components up to 3, products up to ~100; double
// rounding gives ~1e-14 there, so 1e-12 is far above noise and far below any
// formula error (which shows as O(1)).
#include "quat_test_support.hpp"

using namespace versor;

TEST_CASE("default quaternion is the identity, and factories name their order") {
    CHECK(Quatd() == Quatd::fromWxyz(1, 0, 0, 0));
    const Quatd a = Quatd::fromWxyz(1, 2, 3, 4), b = Quatd::fromXyzw(2, 3, 4, 1);
    CHECK(a == b);
    CHECK(a.w() == 1);
    CHECK(a.x() == 2);
    CHECK(a.y() == 3);
    CHECK(a.z() == 4);
    CHECK(Quatd::fromScalarVector(1, {2, 3, 4}) == a);
    CHECK(Quatd::pure({2, 3, 4}) == Quatd::fromWxyz(0, 2, 3, 4));
}

TEST_CASE("addition, subtraction and scalar multiplication are componentwise") {
    const Quatd a = Quatd::fromWxyz(1, 2, 3, 4), b = Quatd::fromWxyz(-5, 6, 0.5, 8);
    CHECK(a + b == Quatd::fromWxyz(-4, 8, 3.5, 12));
    CHECK(a - b == Quatd::fromWxyz(6, -4, 2.5, -4));
    CHECK(2.0 * a == Quatd::fromWxyz(2, 4, 6, 8));
    CHECK(a * 2.0 == 2.0 * a);
    CHECK(-a == Quatd::fromWxyz(-1, -2, -3, -4));
    CHECK(a + b == b + a);
}

TEST_CASE("the Hamilton product is associative and distributive") {
    for (int n = 0; n < 2000; ++n) {
        const Quatd p = test::randomQuaternion(), q = test::randomQuaternion(), r = test::randomQuaternion();
        CHECK(test::close((p * q) * r, p * (q * r), 1e-12));
        CHECK(test::close(p * (q + r), p * q + p * r, 1e-12));
        CHECK(test::close((q + r) * p, q * p + r * p, 1e-12));
        const double s = test::uniform(-3, 3);
        CHECK(test::close(s * (p * q), p * (s * q), 1e-12));  // essay eq. 18
    }
}

TEST_CASE("the Hamilton product is not commutative: pq - qp is twice the cross product of the vector parts") {
    int differing = 0;
    for (int n = 0; n < 1000; ++n) {
        const Quatd p = test::randomQuaternion(), q = test::randomQuaternion();
        const Quatd commutator = p * q - q * p;
        const Vector3<double> expected = 2.0 * glm::cross(p.vector(), q.vector());
        CHECK(std::abs(commutator.w()) <= 1e-12);
        CHECK(test::close(commutator.vector(), expected, 1e-12));
        if (norm(commutator) > 1e-6) ++differing;
    }
    CHECK(differing == 1000);
}

TEST_CASE("conjugate, dot and norm") {
    const Quatd q = Quatd::fromWxyz(1, -2, 3, -4);
    CHECK(conjugate(q) == Quatd::fromWxyz(1, 2, -3, 4));
    CHECK(dot(q, q) == 30);
    CHECK(norm(q) == doctest::Approx(std::sqrt(30.0)).epsilon(1e-15));
    for (int n = 0; n < 1000; ++n) {
        const Quatd a = test::randomQuaternion(), b = test::randomQuaternion();
        CHECK(test::close(conjugate(a * b), conjugate(b) * conjugate(a), 1e-12));
        CHECK(test::close(a * conjugate(a), Quatd::fromWxyz(normSquared(a), 0, 0, 0), 1e-12));
    }
}

TEST_CASE("norm does not overflow or underflow") {
    CHECK(norm(Quatd::fromWxyz(1e200, 1e200, 0, 0)) == doctest::Approx(std::sqrt(2.0) * 1e200));
    CHECK(norm(Quatd::fromWxyz(3e-200, 4e-200, 0, 0)) == doctest::Approx(5e-200));
    const auto tiny = normalized(Quatd::fromWxyz(0, 3e-300, 0, 4e-300));
    REQUIRE(tiny);
    CHECK(test::close(*tiny, Quatd::fromWxyz(0, 0.6, 0, 0.8), 1e-15));
}

TEST_CASE("normalization: unit result for any finite non-zero input, empty for zero and non-finite") {
    for (int n = 0; n < 1000; ++n) {
        const auto u = normalized(test::randomQuaternion());
        REQUIRE(u);
        CHECK(isUnit(*u));
    }
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_FALSE(normalized(Quatd::fromWxyz(0, 0, 0, 0)));
    CHECK_FALSE(normalized(Quatd::fromWxyz(0, 0, 0, 4.9e-324)));  // denormal: no reliable direction
    CHECK_FALSE(normalized(Quatd::fromWxyz(nan, 0, 0, 0)));
    CHECK_FALSE(normalized(Quatd::fromWxyz(1, inf, 0, 0)));
    CHECK_FALSE(normalized(Quatf::fromWxyz(0, 0, 0, 0)));
}

TEST_CASE("inverse: q q^-1 = q^-1 q = 1, empty for zero") {
    for (int n = 0; n < 1000; ++n) {
        const Quatd q = test::randomQuaternion();
        const auto inv = inverse(q);
        REQUIRE(inv);
        CHECK(test::close(q * *inv, Quatd(), 1e-13));
        CHECK(test::close(*inv * q, Quatd(), 1e-13));
    }
    CHECK_FALSE(inverse(Quatd::fromWxyz(0, 0, 0, 0)));
    const Quatd unit = test::randomRotation();
    CHECK(test::close(*inverse(unit), conjugate(unit), 1e-15));
}

TEST_CASE("exp and log are inverse to each other") {
    for (int n = 0; n < 2000; ++n) {
        const Quatd q = test::randomQuaternion();
        CHECK(test::close(exp(log(q)), q, 1e-12));
        // log(exp(p)) = p while the vector part is shorter than π (principal branch).
        const double w = test::uniform(-2, 2);  // drawn first whatever order a call's arguments take
        const Quatd p = Quatd::fromScalarVector(w, test::randomVector(1.0));
        CHECK(test::close(log(exp(p)), p, 1e-12));
    }
    CHECK(exp(Quatd::fromWxyz(0, 0, 0, 0)) == Quatd());
    CHECK(test::close(log(Quatd::fromWxyz(-2, 0, 0, 0)), Quatd::fromWxyz(std::log(2.0), std::numbers::pi, 0, 0), 1e-15));
    CHECK(test::close(exp(Quatd::fromWxyz(0, std::numbers::pi / 2, 0, 0)), Quatd::fromWxyz(0, 1, 0, 0), 1e-15));
    CHECK_THROWS_AS(log(Quatd::fromWxyz(0, 0, 0, 0)), ContractViolation);
}

TEST_CASE("pow: integer powers are repeated products, and q^t scales the angle") {
    for (int n = 0; n < 500; ++n) {
        const Quatd q = test::randomQuaternion(1.0);
        CHECK(test::close(pow(q, 2.0), q * q, 1e-12));
        CHECK(test::close(pow(q, 3.0), q * q * q, 1e-11));
        CHECK(test::close(pow(q, 0.0), Quatd(), 1e-15));
        const Quatd u = test::randomRotation();
        const Quatd half = pow(u, 0.5);
        CHECK(test::close(half * half, u, 1e-13));
    }
}

TEST_CASE("float quaternions work too") {
    const Quatf q = Quatf::fromWxyz(2, 3, -4, 5);
    const auto u = normalized(q);
    REQUIRE(u);
    CHECK(u->y() == doctest::Approx(-4 / (3 * std::sqrt(6.0))).epsilon(1e-6));
    CHECK(test::close(*u * conjugate(*u), Quatf(), 1e-6f));
}

TEST_CASE("operator<< prints w first and names it") {
    std::ostringstream out;
    out << Quatd::fromWxyz(1, 2, 3, 4);
    CHECK(out.str() == "wxyz(1, 2, 3, 4)");
}

// The random inputs above must be the same under every standard library:
// these pin the engine to the standard's sequence and the mappings in
// random_seed.hpp to their written recipes, with values worked out by hand.
namespace {
/// An engine that gives the outputs it is handed, in turn.
struct ScriptedEngine {
    using result_type = std::uint64_t;
    static constexpr result_type min() { return 0; }
    static constexpr result_type max() { return ~result_type{0}; }
    result_type outputs[4]{};
    std::size_t taken = 0;
    result_type operator()() {
        REQUIRE(taken < 4);
        return outputs[taken++];
    }
};
constexpr std::uint64_t kTop = std::uint64_t{1} << 63;  // 2^63
}  // namespace

TEST_CASE("test inputs: mt19937_64 gives the standard's sequence, and a case's seed is FNV-1a of its name") {
    std::mt19937_64 standard;
    standard.discard(9999);
    CHECK(standard() == 9981545732273789042ULL);  // [rand.predef]
    // Published FNV-1a 64-bit test vectors.
    CHECK(test::seedOf("") == 0xcbf29ce484222325ULL);
    CHECK(test::seedOf("a") == 0xaf63dc4c8601ec8cULL);
    CHECK(test::seedOf("foobar") == 0x85944171f73967e8ULL);
}

TEST_CASE("test inputs: whole numbers are the high word of output times range, the uneven remainder drawn again") {
    // n = 10: 2^64 mod 10 = 6, so an output whose product has a low word below 6 is drawn again.
    ScriptedEngine e{{0, kTop, kTop + 1, 0}};
    // 0 * 10 and 2^63 * 10 = 5 * 2^64 have low word 0; (2^63 + 1) * 10 = 5 * 2^64 + 10 stands.
    CHECK(test::uniformBelow(e, 10) == 5);
    CHECK(e.taken == 3);
    ScriptedEngine top{{~std::uint64_t{0}}};
    CHECK(test::uniformBelow(top, 10) == 9);  // (2^64 - 1) * 10 = 9 * 2^64 + (2^64 - 10)
    // n = 2^64 - 1: (2^64 - 1)^2 = (2^64 - 2) * 2^64 + 1, and 2^64 mod n = 1, so it stands.
    ScriptedEngine wide{{~std::uint64_t{0}}};
    CHECK(test::uniformBelow(wide, ~std::uint64_t{0}) == ~std::uint64_t{0} - 1);
    ScriptedEngine shifted{{kTop + 1}};
    CHECK(test::uniformInt(shifted, -5, 4) == 0);  // -5 + 5
    ScriptedEngine byte{{0xab00000000000000ULL}};
    CHECK(test::uniformInt(byte, 0, 255) == 0xab);  // a power of two range takes the top bits
    ScriptedEngine whole{{0}};
    CHECK(test::uniformInt(whole, std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max()) ==
          std::numeric_limits<std::int64_t>::min());  // all 2^64 values: the output as it is, from lo
    CHECK(whole.taken == 1);
    std::mt19937_64 standard;  // its first outputs: 14514284786278117030, 4620546740167642908
    CHECK(test::uniformReal(standard, 0, 1) == 0x1.92da3239eded5p-1);  // (14514284786278117030 >> 11) * 2^-53
    CHECK(test::uniformBelow(standard, 10) == 2);                       // floor(4620546740167642908 * 10 / 2^64)
}

TEST_CASE("test inputs: reals are the top 53 bits of an output, scaled from lo up to hi") {
    ScriptedEngine e{{0, kTop, ~std::uint64_t{0}, 0x7ff}};
    CHECK(test::uniformReal(e, 0, 1) == 0.0);
    CHECK(test::uniformReal(e, 0, 1) == 0.5);
    CHECK(test::uniformReal(e, 0, 1) == 1 - 0x1.0p-53);  // (2^53 - 1) * 2^-53, the largest below 1
    CHECK(test::uniformReal(e, 0, 1) == 0.0);            // the low 11 bits are not used
    ScriptedEngine half{{kTop}};
    CHECK(test::uniformReal(half, -3, 5) == 1.0);  // -3 + 8 * 0.5
}
