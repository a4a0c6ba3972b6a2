// The Document's undoable edits (docs/design.md §7). Each command holds the state before and after, so undo and redo
// never re-read a file or recompute anything themselves: the Document schedules the detection.
#pragma once

#include "document.h"

#include <QUndoCommand>

namespace symskel::gui {

/// A load (cloud, skeleton, map, a pair, a session): inputs and parameters before and after.
class InputsCommand : public QUndoCommand {
 public:
  InputsCommand(Document* doc, Inputs before, Inputs after, core::Params paramsBefore, core::Params paramsAfter,
                const QString& text);
  void undo() override;
  void redo() override;

 private:
  Document* m_doc;
  Inputs m_before;
  Inputs m_after;
  core::Params m_paramsBefore;
  core::Params m_paramsAfter;
};

/// A change of parameters. Consecutive changes of the same single parameter merge (a slider drag is one step).
class ParamsCommand : public QUndoCommand {
 public:
  /// `parameter` names the single changed parameter, or is empty for a replacement of several.
  ParamsCommand(Document* doc, core::Params before, core::Params after, QString parameter, const QString& text);
  void undo() override;
  void redo() override;
  [[nodiscard]] int id() const override { return 1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Document* m_doc;
  core::Params m_before;
  core::Params m_after;
  QString m_parameter;
};

}  // namespace symskel::gui
