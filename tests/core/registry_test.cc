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

TEST(InputErrorTest, FormatsOneLineWithOrWithoutALocation) {
  EXPECT_STREQ(InputError("a.json", "/x", "bad").what(), "a.json: /x: bad");
  EXPECT_STREQ(InputError("command line", "", "bad").what(), "command line: bad");
}

}  // namespace
}  // namespace foa
