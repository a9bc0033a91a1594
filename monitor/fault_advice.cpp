#include "monitor/fault_advice.hpp"

#include <QCoreApplication>

namespace pdk::monitor {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("FaultAdvice", text); }

}  // namespace

FaultAdvice adviceFor(const Error& error, const QString& engineMessage) {
  FaultAdvice a;
  a.details = engineMessage.isEmpty() ? QString::fromStdString(error.message) : engineMessage;
  using A = OperatorAction;
  switch (error.code) {
    case ErrorCode::Aborted:
      a.title = tr("Emergency stop: the robot and the tool are halted");
      a.actions = {A::Retry, A::Stop};
      break;
    case ErrorCode::LostPart:
      a.title = tr("The gripper did not get the part or lost it");
      a.actions = {A::SkipPart, A::Stop};
      a.needsReset = false;
      break;
    case ErrorCode::HardwareFault:
      a.title = tr("A device reported a fault");
      a.actions = {A::Retry, A::Stop};
      break;
    case ErrorCode::NotConnected:
    case ErrorCode::Timeout:
      a.title = tr("A device does not answer");
      a.actions = {A::Retry, A::Stop};
      break;
    case ErrorCode::PlanningFailed:
    case ErrorCode::Unreachable:
    case ErrorCode::Collision:
      a.title = tr("The robot cannot reach the parts that are left");
      a.actions = {A::Retry, A::SkipPart, A::Stop};
      break;
    default:
      a.title = tr("The cell stopped on a fault");
      a.actions = {A::Retry, A::Stop};
      break;
  }
  return a;
}

QString actionLabel(OperatorAction action) {
  switch (action) {
    case OperatorAction::Retry:
      return tr("Reset and retry");
    case OperatorAction::SkipPart:
      return tr("Skip the part and go on");
    case OperatorAction::Stop:
      return tr("Stop the run");
  }
  return {};
}

}  // namespace pdk::monitor
