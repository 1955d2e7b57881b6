// The JSON writer: fixed decimals, the caller's layout, nlohmann's escaping.
#include "ifom/common/json.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using ifom::json::Json;

TEST(JsonWriter, FixedNumbersKeepTheirDecimalsAndNeverShowMinusZero) {
  EXPECT_EQ(ifom::json::fixed_text(0.01, 3), "0.010");
  EXPECT_EQ(ifom::json::fixed_text(-0.0001, 2), "0.00");
  EXPECT_EQ(ifom::json::fixed_text(-1.25, 1), "-1.2"); // printf rounding, as before
  const Json doc = {{"period_s", ifom::json::fixed(0.01, 3)},
                    {"none", ifom::json::fixed(std::optional<double>{}, 3)}};
  EXPECT_EQ(ifom::json::dump_one_line(doc), R"({"period_s": 0.010, "none": null})");
}

TEST(JsonWriter, TheLayoutPutsChosenContainersOnOneLine) {
  Json doc;
  doc["name"] = "run";
  doc["order"] = {"V1", "V2"};
  doc["pairs"] = Json::array({Json{{"front", "V1"}, {"rear", "V2"}}});
  doc["empty"] = Json::array();
  const auto leaves = [](const std::string &, const Json &value, int) {
    return ifom::json::is_leaf(value);
  };
  EXPECT_EQ(ifom::json::dump(doc, leaves), "{\n"
                                           "  \"name\": \"run\",\n"
                                           "  \"order\": [\"V1\", \"V2\"],\n"
                                           "  \"pairs\": [\n"
                                           "    {\"front\": \"V1\", \"rear\": \"V2\"}\n"
                                           "  ],\n"
                                           "  \"empty\": []\n"
                                           "}");
}

TEST(JsonWriter, StringsAreEscapedAndTheTextReadsBack) {
  Json doc;
  doc["text"] = std::string("a \"quote\", a \\ and\ta\nnew line \x01");
  doc["value"] = ifom::json::fixed(1.5, 2);
  const std::string text = ifom::json::dump_one_line(doc);
  EXPECT_EQ(text, R"({"text": "a \"quote\", a \\ and\ta\nnew line \u0001", "value": 1.50})");
  const Json back = Json::parse(text);
  EXPECT_EQ(back["text"], doc["text"]);
  EXPECT_DOUBLE_EQ(back["value"].get<double>(), 1.5);
}

TEST(JsonWriter, InvalidUtf8IsReplacedNotThrown) {
  const Json doc = {{"text", std::string("\xff")}};
  EXPECT_EQ(ifom::json::dump_one_line(doc), "{\"text\": \"\xEF\xBF\xBD\"}");
}

} // namespace
