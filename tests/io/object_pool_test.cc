#include "core/io/bop/object_pool.h"

#include <catch2/catch.hpp>

#include "core/util/errors.h"
#include "tests/support/temp_dir.h"

namespace ppc {
namespace {

using Catch::Matchers::Contains;

const std::vector<int> kIds = {1, 2, 3, 4, 5, 7, 9, 12};

TEST_CASE("ObjectPool.Nominal", "[io]") {
  CHECK(ParseObjectPool("1,4,7", kIds, "m.json") == std::vector<int>{1, 4, 7});
  CHECK(ParseObjectPool("1-5,9", kIds, "m.json") == std::vector<int>{1, 2, 3, 4, 5, 9});
  CHECK(ParseObjectPool(" 9 , 2-3 ", kIds, "m.json") == std::vector<int>{2, 3, 9});  // sorted
  CHECK(ParseObjectPool("3,3,1-3", kIds, "m.json") == std::vector<int>{1, 2, 3});    // no repeats
  CHECK(ParseObjectPool("all", kIds, "m.json") == kIds);
  CHECK(ParseObjectPool(" all ", kIds, "m.json") == kIds);
  CHECK(ParseObjectPool("12-12", kIds, "m.json") == std::vector<int>{12});
}

TEST_CASE("ObjectPool.Errors", "[io]") {
  CHECK_THROWS_AS(ParseObjectPool("6", kIds, "m.json"), ConfigError);
  CHECK_THROWS_WITH(ParseObjectPool("6", kIds, "m.json"),
                    Contains("obj_id 6 is not in m.json") && Contains("ids 1..12"));
  CHECK_THROWS_WITH(ParseObjectPool("4-7", kIds, "m.json"), Contains("obj_id 6 (from '4-7')"));
  CHECK_THROWS_WITH(ParseObjectPool("", kIds, "m.json"), Contains("empty selection"));
  CHECK_THROWS_WITH(ParseObjectPool("  ", kIds, "m.json"), Contains("empty selection"));
  CHECK_THROWS_WITH(ParseObjectPool("1,,2", kIds, "m.json"), Contains("empty item"));
  CHECK_THROWS_WITH(ParseObjectPool("1,", kIds, "m.json"), Contains("empty item"));
  CHECK_THROWS_WITH(ParseObjectPool("a", kIds, "m.json"), Contains("'a' is not an obj_id"));
  CHECK_THROWS_WITH(ParseObjectPool("-3", kIds, "m.json"), Contains("'-3' is not a range"));
  CHECK_THROWS_WITH(ParseObjectPool("1-", kIds, "m.json"), Contains("'1-' is not a range"));
  CHECK_THROWS_WITH(ParseObjectPool("1-2-3", kIds, "m.json"), Contains("not a range"));
  CHECK_THROWS_WITH(ParseObjectPool("5-2", kIds, "m.json"), Contains("runs backwards"));
  CHECK_THROWS_WITH(ParseObjectPool("all,3", kIds, "m.json"), Contains("'all' cannot be combined"));
  CHECK_THROWS_WITH(ParseObjectPool("all", {}, "m.json"), Contains("m.json lists no objects"));
  CHECK_THROWS_WITH(ParseObjectPool("1.5", kIds, "m.json"), Contains("object pool '1.5'"));
}

TEST_CASE("ObjectPool.FromModelsInfo", "[io]") {
  testing::TempDir dir;
  ModelsInfo info;
  for (const int id : {2, 5, 6}) {
    info[id].obj_id = id;
    info[id].diameter_mm = 10;
  }
  WriteModelsInfo(info, dir.File("models_info.json"));
  CHECK(ReadObjectPool("all", dir.File("models_info.json")) == std::vector<int>{2, 5, 6});
  CHECK(ReadObjectPool("5-6", dir.File("models_info.json")) == std::vector<int>{5, 6});
  CHECK_THROWS_WITH(ReadObjectPool("1", dir.File("models_info.json")), Contains("models_info.json"));
  CHECK_THROWS_AS(ReadObjectPool("all", dir.File("none.json")), IoError);
}

}  // namespace
}  // namespace ppc
