#include "model/Document.h"
#include "model/UndoStack.h"
#include "model/commands/AddLayerCommand.h"
#include "model/commands/RemoveLayerCommand.h"
#include "model/commands/SetLayerDataCommand.h"
#include "model/commands/SetLayerDisplayCommand.h"
#include "model/commands/SetStrokesCommand.h"

#include <gtest/gtest.h>

using namespace hairdig;

namespace {
Layer hairLayer(const std::string& name, int strands) {
  auto h = std::make_shared<Hairstyle>();
  for (int i = 0; i < strands; ++i) {
    std::vector<Vec3f> s = {{float(i), 0, 0}, {float(i), 1, 0}};
    h->addStrand(s);
  }
  Layer l;
  l.name = name;
  l.data = std::shared_ptr<const Hairstyle>(h);
  return l;
}
}  // namespace

TEST(Document, UndoRedoRestoresEveryState) {
  Document doc;
  UndoStack stack(doc);
  int notifications = 0;
  doc.addObserver([&](const DocumentChange&) { ++notifications; });

  stack.push(std::make_unique<AddLayerCommand>(hairLayer("a", 3)));
  stack.push(std::make_unique<AddLayerCommand>(hairLayer("b", 5)));
  ASSERT_EQ(doc.layers().size(), 2u);
  const LayerId a = doc.layers()[0].id;
  const LayerId b = doc.layers()[1].id;

  stack.push(std::make_unique<SetLayerDataCommand>(a, hairLayer("x", 7).data, "Cut"));
  EXPECT_EQ(doc.find(a)->get<Hairstyle>()->strandCount(), 7u);
  stack.push(std::make_unique<RemoveLayerCommand>(a));
  EXPECT_EQ(doc.layers().size(), 1u);

  stack.undo();   // remove
  ASSERT_EQ(doc.layers().size(), 2u);
  EXPECT_EQ(doc.layers()[0].id, a);   // same position, same id
  EXPECT_EQ(doc.find(a)->get<Hairstyle>()->strandCount(), 7u);
  stack.undo();   // set data
  EXPECT_EQ(doc.find(a)->get<Hairstyle>()->strandCount(), 3u);
  stack.undo();
  stack.undo();
  EXPECT_TRUE(doc.layers().empty());
  EXPECT_FALSE(stack.canUndo());

  stack.redo();
  stack.redo();
  EXPECT_EQ(doc.layers().size(), 2u);
  EXPECT_EQ(doc.find(b)->get<Hairstyle>()->strandCount(), 5u);
  EXPECT_GT(notifications, 8);
}

TEST(Document, DisplayChangesMergeIntoOneStep) {
  Document doc;
  UndoStack stack(doc);
  stack.push(std::make_unique<AddLayerCommand>(hairLayer("a", 1)));
  const LayerId a = doc.layers()[0].id;
  for (int i = 1; i <= 10; ++i) {
    LayerDisplay d = doc.find(a)->display;
    d.opacity = 1.f - 0.05f * i;
    stack.push(std::make_unique<SetLayerDisplayCommand>(a, d));
  }
  EXPECT_EQ(stack.count(), 2u);
  EXPECT_NEAR(doc.find(a)->display.opacity, 0.5f, 1e-6f);
  stack.undo();
  EXPECT_NEAR(doc.find(a)->display.opacity, 1.f, 1e-6f);
}

TEST(Document, NewPushDropsRedoTail) {
  Document doc;
  UndoStack stack(doc);
  Stroke2D s;
  s.points = {{0, 0}, {10, 10}};
  stack.push(std::make_unique<SetStrokesCommand>(std::vector<Stroke2D>{s}, "Draw"));
  stack.undo();
  EXPECT_TRUE(doc.strokes().empty());
  stack.push(std::make_unique<SetStrokesCommand>(std::vector<Stroke2D>{s, s}, "Draw 2"));
  EXPECT_FALSE(stack.canRedo());
  EXPECT_EQ(doc.strokes().size(), 2u);
  EXPECT_EQ(stack.count(), 1u);
}
