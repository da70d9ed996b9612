#include "foa/registry.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace foa {
namespace {

struct Shape {
  virtual ~Shape() = default;
  virtual int corners() const = 0;
};
struct Triangle : Shape {
  int corners() const override { return 3; }
};
struct Square : Shape {
  int corners() const override { return 4; }
};

TEST(RegistryTest, CreatesByName) {
  Registry<Shape> shapes("shape");
  shapes.Register("triangle", "three corners", [] { return std::make_unique<Triangle>(); });
  shapes.Register("square", "four corners", [] { return std::make_unique<Square>(); });
  EXPECT_EQ(shapes.Create("square")->corners(), 4);
  EXPECT_EQ(shapes.Create("triangle")->corners(), 3);
  EXPECT_TRUE(shapes.Contains("square"));
  EXPECT_FALSE(shapes.Contains("circle"));
  EXPECT_EQ(shapes.names(), (std::vector<std::string>{"square", "triangle"}));
  EXPECT_EQ(shapes.description("triangle"), "three corners");
}

TEST(RegistryTest, UnknownNameListsTheKnownOnesAndWhereItCameFrom) {
  Registry<Shape> shapes("shape");
  shapes.Register("triangle", "", [] { return std::make_unique<Triangle>(); });
  shapes.Register("square", "", [] { return std::make_unique<Square>(); });
  try {
    shapes.Create("circle", "scene.json", "/metric");
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "scene.json: /metric: unknown shape 'circle' (known: square, triangle)");
    EXPECT_EQ(error.source(), "scene.json");
    EXPECT_EQ(error.location(), "/metric");
  }
}

TEST(RegistryTest, RefusesADuplicateName) {
  Registry<Shape> shapes("shape");
  shapes.Register("square", "", [] { return std::make_unique<Square>(); });
  EXPECT_THROW(shapes.Register("square", "", [] { return std::make_unique<Square>(); }),
               InputError);
}

// A polygon of `sides` corners, 3 to 12.
struct Polygon : Shape {
  explicit Polygon(int sides) : sides(sides) {}
  int corners() const override { return sides; }
  int sides;
};

Registry<Shape> PolygonRegistry() {
  Registry<Shape> shapes("shape");
  shapes.Register("polygon", "regular polygon", {{"sides", "3 to 12, default 5"}},
                  [](const Parameters& parameters, std::string* why) -> std::unique_ptr<Shape> {
                    auto sides = parameters.find("sides");
                    const double value = sides == parameters.end() ? 5 : sides->second;
                    if (!(value >= 3 && value <= 12)) {
                      *why = "sides must be in [3, 12]";
                      return nullptr;
                    }
                    return std::make_unique<Polygon>(static_cast<int>(value));
                  });
  shapes.Register("square", "four corners", [] { return std::make_unique<Square>(); });
  return shapes;
}

// The what() of the InputError `create` throws.
template <typename Create>
std::string ErrorOf(const Create& create) {
  try {
    create();
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(RegistryTest, ParametersReachTheFactoryAndDefaultWhenAbsent) {
  const Registry<Shape> shapes = PolygonRegistry();
  EXPECT_EQ(shapes.Create("polygon")->corners(), 5);
  EXPECT_EQ(shapes.Create("polygon", {{"sides", 8}})->corners(), 8);
  ASSERT_EQ(shapes.parameters("polygon").size(), 1u);
  EXPECT_EQ(shapes.parameters("polygon")[0].name, "sides");
  EXPECT_TRUE(shapes.parameters("square").empty());
}

TEST(RegistryTest, BadParametersAreInputErrorsAtTheGivenLocation) {
  const Registry<Shape> shapes = PolygonRegistry();
  EXPECT_EQ(ErrorOf([&] { shapes.Create("polygon", {{"sides", 2}}, "command line", "--sides"); }),
            "command line: --sides: shape 'polygon': sides must be in [3, 12]");
  EXPECT_EQ(ErrorOf([&] { shapes.Create("polygon", {{"side", 4}}, "f.json", "/shape"); }),
            "f.json: /shape: shape 'polygon' takes no parameter 'side' (it takes: sides)");
  EXPECT_EQ(ErrorOf([&] { shapes.Create("square", {{"sides", 4}}, "f.json", "/shape"); }),
            "f.json: /shape: shape 'square' takes no parameter 'sides' (it takes none)");
}

TEST(InputErrorTest, FormatsOneLineWithOrWithoutALocation) {
  EXPECT_STREQ(InputError("a.json", "/x", "bad").what(), "a.json: /x: bad");
  EXPECT_STREQ(InputError("command line", "", "bad").what(), "command line: bad");
}

// A message quoted from a parser (yaml-cpp's may hold a newline) or a file
// name with a tab stays one printable line, in what() and in every part.
TEST(InputErrorTest, EscapesControlCharactersSoItIsAlwaysOneLine) {
  const InputError error("in\tput.yaml", "/a\nb", "invalid\nbyte \x01 and \x7f");
  EXPECT_STREQ(error.what(), "in\\tput.yaml: /a\\nb: invalid\\nbyte \\u0001 and \\u007f");
  EXPECT_EQ(error.source(), "in\\tput.yaml");
  EXPECT_EQ(error.location(), "/a\\nb");
  EXPECT_EQ(error.message(), "invalid\\nbyte \\u0001 and \\u007f");
  EXPECT_EQ(EscapeControlCharacters("caf\xc3\xa9 \r"), "caf\xc3\xa9 \\u000d");  // UTF-8 kept
}

}  // namespace
}  // namespace foa
