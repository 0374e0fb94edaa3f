// The GUI's library on a server that cannot be reached: the error is posted
// (without the URI's password) and the drawing stays as it was.
#include <gtest/gtest.h>

#include "sketch/document.h"
#include "ui/commands.h"

using namespace ms;
using namespace ms::ui;

TEST(UiLibraryServer, AnUnreachableServerIsPostedAndTheDrawingKept) {
  AppState s;
  s.doc.tpose.set(SketchJoint::root, {400, 300});
  s.doc.initial.strokes.push_back({{{10, 10, 0, 1}, {20, 30, 0.1, 1}}, ""});
  const std::string before = serializeSketch(s.doc);
  // Port 1 on loopback: nothing listens there (refused at once).
  openLibrary(s, "postgresql://artist:Pw-Not-Shown@127.0.0.1:1/studio");
  if (s.libraryMessage && s.libraryMessage->find("built without PostgreSQL") != std::string::npos)
    GTEST_SKIP() << *s.libraryMessage;
  EXPECT_EQ(serializeSketch(s.doc), before) << "the drawing changed";
  EXPECT_FALSE(s.library);
  ASSERT_TRUE(s.libraryMessage);
  EXPECT_NE(s.libraryMessage->find("the library server is unreachable"), std::string::npos) << *s.libraryMessage;
  EXPECT_EQ(s.libraryMessage->find("Pw-Not-Shown"), std::string::npos) << *s.libraryMessage;
  ASSERT_FALSE(s.messages.empty());
  EXPECT_EQ(s.messages.back().tier, Message::error);
  EXPECT_EQ(s.messages.back().text.find("Pw-Not-Shown"), std::string::npos);
}
