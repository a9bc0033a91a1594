#pragma once
// Plain words for the operator: what a fault means and what can be done about it.

#include <QString>
#include <QStringList>

#include "engine/core/error.hpp"

namespace pdk::monitor {

/// What the operator may do after a fault.
enum class OperatorAction {
  Retry,     ///< reset the fault and run again
  SkipPart,  ///< go on with the next part (the engine put this one on its avoid list)
  Stop       ///< end the run
};

/// A fault as the operator sees it.
struct FaultAdvice {
  QString title;    ///< short plain-words headline, e.g. "The gripper lost the part"
  QString details;  ///< the engine's message: what happened and what to check
  QList<OperatorAction> actions;
  bool needsReset = true;  ///< the run is faulted and must be reset before it can go on
};

/// Advice for an engine fault (error code and the engine's "what to do" message).
FaultAdvice adviceFor(const Error& error, const QString& engineMessage);

/// Button text of an action.
QString actionLabel(OperatorAction action);

}  // namespace pdk::monitor
