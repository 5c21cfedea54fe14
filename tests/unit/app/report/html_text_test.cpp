// Text from a run made safe for the report page (app/report/html_text.h).
#include <gtest/gtest.h>

#include "app/report/html_text.h"

namespace debrisbox {
namespace {

TEST(HtmlText, EscapesEveryCharacterThatCouldOpenMarkupOrCloseAnAttribute) {
  EXPECT_EQ(html_escape("<script>a & b \"c\" 'd'</script>"),
            "&lt;script&gt;a &amp; b &quot;c&quot; &#39;d&#39;&lt;/script&gt;");
  EXPECT_EQ(html_escape("plain"), "plain");
}

TEST(HtmlText, ValuesReadAsAPersonReadsThemAndAreEscaped) {
  EXPECT_EQ(html_value(nlohmann::json(0.1234567891)), "0.123457");
  EXPECT_EQ(html_value(nlohmann::json(42)), "42");
  EXPECT_EQ(html_value(nlohmann::json(true)), "yes");
  EXPECT_EQ(html_value(nlohmann::json()), "&ndash;");
  EXPECT_EQ(html_value(nlohmann::json("<b>")), "&lt;b&gt;");
}

TEST(HtmlText, LeavesArePointersAndLongArraysOneRow) {
  const auto leaves = html_leaves(nlohmann::json{{"a", {{"b<", 1}}}, {"list", std::vector<int>(20, 0)}, {"v", {1, 2}}});
  ASSERT_EQ(leaves.size(), 3u);
  EXPECT_EQ(leaves[0].first, "/a/b&lt;");
  EXPECT_EQ(leaves[1].second, "20 values");
  EXPECT_EQ(leaves[2].second, "[1,2]");
}

}  // namespace
}  // namespace debrisbox
