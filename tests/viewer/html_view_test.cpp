// The page as the writer assembles it: every slot filled, the data kept inside its script
// element whatever its strings hold, the title escaped, the extensions that make a view.

#include "viewer/html_view.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "viewer/page_assets.h"

namespace flypath::viewer {
namespace {

TEST(HtmlView, HtmlAndHtmExtensionsMakeAView) {
  EXPECT_TRUE(isHtmlViewPath("view.html"));
  EXPECT_TRUE(isHtmlViewPath("out/VIEW.HTM"));
  EXPECT_TRUE(isHtmlViewPath("a.b.Html"));
  EXPECT_FALSE(isHtmlViewPath("view.png"));
  EXPECT_FALSE(isHtmlViewPath("html"));
  EXPECT_FALSE(isHtmlViewPath("view.html.png"));
}

TEST(HtmlView, EverySlotIsFilledAndTheScriptsAreInlinedWhole) {
  ViewData data;
  data.json = R"({"pathFile":"x"})";
  data.meshBytes = {'f', 'o', 'o'};
  const std::string page = htmlViewPage(data, "a <b> & \"c\"");
  for (const char* slot :
       {"@TITLE@", "@STYLE@", "@DATA@", "@MESHES@", "@THREE@", "@ORBIT_CONTROLS@", "@SCRIPT@"})
    EXPECT_EQ(page.find(slot), std::string::npos) << slot;
  EXPECT_NE(page.find("<title>a &lt;b&gt; &amp; &quot;c&quot;</title>"), std::string::npos);
  EXPECT_NE(page.find(">Zm9v</script>"), std::string::npos);
  EXPECT_NE(page.find(std::string(kThreeJs)), std::string::npos);
  EXPECT_NE(page.find(std::string(kOrbitControlsJs)), std::string::npos);
  EXPECT_NE(page.find(std::string(kViewJs)), std::string::npos);
  EXPECT_NE(page.find(std::string(kViewCss)), std::string::npos);
  EXPECT_NE(page.find("REVISION=\"111\""), std::string::npos) << "three.js r111";
}

TEST(HtmlView, DataCannotCloseItsScriptElement) {
  ViewData data;
  data.json = nlohmann::json{{"pathFile", "evil</script><script>alert(1)</script>.yaml"}}.dump();
  const std::string page = htmlViewPage(data, "t");
  const std::size_t start = page.find("id=\"flypath-data\">") + 18;
  const std::size_t end = page.find("</script>", start);
  const nlohmann::json back = nlohmann::json::parse(page.substr(start, end - start));
  EXPECT_EQ(back["pathFile"], "evil</script><script>alert(1)</script>.yaml");
}

}  // namespace
}  // namespace flypath::viewer
