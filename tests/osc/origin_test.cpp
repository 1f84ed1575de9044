// Which pages may open the WebSocket (osc/origin.hpp): the same-origin rule of browsers' WebSocket
// security (RFC 6455 §10.2: the server checks Origin), with the default ports of RFC 6454 §4.
#include <gtest/gtest.h>

#include <versor/osc/origin.hpp>

using versor::osc::origin_allowed;

TEST(Origin, NoOriginIsNotABrowserAndIsAccepted) { EXPECT_TRUE(origin_allowed("", "127.0.0.1:5678", {})); }

TEST(Origin, ThePagesOfThisServerAreAccepted) {
  EXPECT_TRUE(origin_allowed("http://127.0.0.1:5678", "127.0.0.1:5678", {}));
  EXPECT_TRUE(origin_allowed("http://LocalHost:5678", "localhost:5678", {}));
  EXPECT_TRUE(origin_allowed("http://stage.local", "stage.local:80", {}));   // 80: http's default
  EXPECT_TRUE(origin_allowed("https://stage.local:443", "stage.local", {}));  // 443: https's
  EXPECT_TRUE(origin_allowed("http://[::1]:5678", "[::1]:5678", {}));
}

TEST(Origin, OtherPagesAreRefused) {
  EXPECT_FALSE(origin_allowed("https://evil.example", "127.0.0.1:5678", {}));
  EXPECT_FALSE(origin_allowed("http://127.0.0.1:9999", "127.0.0.1:5678", {}));  // another port: another origin
  EXPECT_FALSE(origin_allowed("https://127.0.0.1:5678", "127.0.0.1:80", {}));   // the scheme's port is not Host's
  EXPECT_FALSE(origin_allowed("http://127.0.0.1.evil.example:5678", "127.0.0.1:5678", {}));
  EXPECT_FALSE(origin_allowed("null", "127.0.0.1:5678", {}));  // a file:// page, a sandboxed frame
  EXPECT_FALSE(origin_allowed("http://127.0.0.1:5678", "", {}));
}

TEST(Origin, ListedPagesAreAccepted) {
  EXPECT_TRUE(origin_allowed("https://score.example", "127.0.0.1:5678", {"https://score.example"}));
  EXPECT_TRUE(origin_allowed("HTTPS://Score.Example", "127.0.0.1:5678", {"https://score.example"}));
  EXPECT_FALSE(origin_allowed("https://other.example", "127.0.0.1:5678", {"https://score.example"}));
  EXPECT_TRUE(origin_allowed("null", "127.0.0.1:5678", {"null"}));
  EXPECT_TRUE(origin_allowed("https://anything.example", "127.0.0.1:5678", {"*"}));
}
