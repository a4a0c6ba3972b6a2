#include "undo_commands.h"

#include <utility>

namespace symskel::gui {

InputsCommand::InputsCommand(Document* doc, Inputs before, Inputs after, core::Params paramsBefore,
                             core::Params paramsAfter, const QString& text)
    : QUndoCommand(text),
      m_doc(doc),
      m_before(std::move(before)),
      m_after(std::move(after)),
      m_paramsBefore(std::move(paramsBefore)),
      m_paramsAfter(std::move(paramsAfter)) {}

void InputsCommand::undo() {
  if (!(m_paramsBefore == m_paramsAfter)) m_doc->applyParams(m_paramsBefore, false);
  m_doc->applyInputs(m_before);
}

void InputsCommand::redo() {
  if (!(m_paramsBefore == m_paramsAfter)) m_doc->applyParams(m_paramsAfter, false);
  m_doc->applyInputs(m_after);
}

ParamsCommand::ParamsCommand(Document* doc, core::Params before, core::Params after, QString parameter,
                             const QString& text)
    : QUndoCommand(text),
      m_doc(doc),
      m_before(std::move(before)),
      m_after(std::move(after)),
      m_parameter(std::move(parameter)) {}

void ParamsCommand::undo() { m_doc->applyParams(m_before, true); }
void ParamsCommand::redo() { m_doc->applyParams(m_after, true); }

bool ParamsCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = static_cast<const ParamsCommand*>(other);
  if (m_parameter.isEmpty() || next->m_parameter != m_parameter) return false;
  m_after = next->m_after;
  setText(next->text());
  return true;
}

}  // namespace symskel::gui
