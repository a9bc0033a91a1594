#include "app/widgets/field_editor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

namespace pdk::gui {
namespace {

using Json = nlohmann::json;
using params::Type;

constexpr double kUnbounded = 1e12;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

QString qs(const std::string& s) { return QString::fromStdString(s); }

/// Decimals that show the step and the minimum of a descriptor.
int decimalsFor(const params::Descriptor& d) {
  double finest = 0.0;
  for (const auto& v : {d.step, d.min}) {
    if (v && std::abs(*v) > 0 && (finest == 0.0 || std::abs(*v) < finest)) finest = std::abs(*v);
  }
  if (finest == 0.0) return 4;
  return std::clamp(static_cast<int>(std::ceil(-std::log10(finest))) + 1, 2, 8);
}

QDoubleSpinBox* makeDoubleSpin(const params::Descriptor& d, const QString& suffix) {
  auto* spin = new QDoubleSpinBox;
  spin->setDecimals(decimalsFor(d));
  spin->setRange(d.min.value_or(-kUnbounded), d.max.value_or(kUnbounded));
  if (d.step) spin->setSingleStep(*d.step);
  if (!suffix.isEmpty()) spin->setSuffix(" " + suffix);
  spin->setKeyboardTracking(false);
  spin->setMinimumWidth(80);
  return spin;
}

/// Sets a spin box value, widening its range when a loaded value lies outside the schema's, so
/// the form shows the value as it is and the engine's message says what is wrong with it.
void setSpin(QDoubleSpinBox* spin, double v) {
  if (v < spin->minimum()) spin->setMinimum(v);
  if (v > spin->maximum()) spin->setMaximum(v);
  spin->setValue(v);
}

bool isScalar(Type t) {
  return t == Type::Bool || t == Type::Int || t == Type::Double || t == Type::String ||
         t == Type::Enum || t == Type::Path;
}

/// A list as one line of text: comma-separated scalars, or JSON for anything else.
QString listToText(const params::Descriptor& d, const Json& v) {
  if (!v.is_array()) return {};
  const bool scalar = !d.children.empty() && isScalar(d.children.front().type);
  if (!scalar) return qs(v.dump());
  QStringList parts;
  for (const auto& e : v) parts << (e.is_string() ? qs(e.get<std::string>()) : qs(e.dump()));
  return parts.join(", ");
}

/// Parses the text of a list editor; nothing when it does not parse.
std::optional<Json> textToList(const params::Descriptor& d, const QString& text) {
  const QString t = text.trimmed();
  const bool scalar = !d.children.empty() && isScalar(d.children.front().type);
  if (!scalar || t.startsWith('[')) {
    if (t.isEmpty()) return Json::array();
    auto j = Json::parse(t.toStdString(), nullptr, false);
    if (j.is_discarded() || !j.is_array()) return std::nullopt;
    return j;
  }
  Json out = Json::array();
  if (t.isEmpty()) return out;
  const Type et = d.children.front().type;
  for (const QString& raw : t.split(',')) {
    const QString item = raw.trimmed();
    bool ok = true;
    switch (et) {
      case Type::Int: {
        const long long n = item.toLongLong(&ok);
        if (!ok) return std::nullopt;
        out.push_back(n);
        break;
      }
      case Type::Double: {
        const double x = item.toDouble(&ok);
        if (!ok) return std::nullopt;
        out.push_back(x);
        break;
      }
      case Type::Bool:
        if (item == "true") out.push_back(true);
        else if (item == "false") out.push_back(false);
        else return std::nullopt;
        break;
      default:
        out.push_back(item.toStdString());
    }
  }
  return out;
}

}  // namespace

FieldEditor::FieldEditor(params::Descriptor descriptor, std::string path,
                         std::function<void()> edited)
    : descriptor_(std::move(descriptor)), path_(std::move(path)), edited_(std::move(edited)) {
  build();
}

FieldEditor::~FieldEditor() = default;

void FieldEditor::markEdited() {
  if (loading_) return;
  explicit_ = true;
  if (edited_) edited_();
}

void FieldEditor::build() {
  const auto& d = descriptor_;
  const QString unit = qs(d.unit);
  const QString tip = qs(d.doc);
  auto edited = [this] { markEdited(); };
  unsetAllowed_ = (d.type == Type::Int || d.type == Type::Double) && d.defaultValue.is_null() &&
                  !d.required;
  switch (d.type) {
    case Type::Bool: {
      auto* box = new QCheckBox;
      connect(box, &QCheckBox::toggled, this, edited);
      editor_ = box;
      parts_ = {box};
      break;
    }
    case Type::Int: {
      auto* spin = new QSpinBox;
      const double lo = d.min.value_or(std::numeric_limits<int>::min());
      const double hi = d.max.value_or(std::numeric_limits<int>::max());
      spin->setRange(static_cast<int>(std::max<double>(lo, std::numeric_limits<int>::min())),
                     static_cast<int>(std::min<double>(hi, std::numeric_limits<int>::max())));
      if (d.step) spin->setSingleStep(std::max(1, static_cast<int>(*d.step)));
      if (!unit.isEmpty()) spin->setSuffix(" " + unit);
      if (unsetAllowed_ && spin->minimum() > std::numeric_limits<int>::min()) {
        spin->setMinimum(spin->minimum() - 1);
        spin->setSpecialValueText(tr("not set"));
        spin->setValue(spin->minimum());
      } else {
        unsetAllowed_ = false;
      }
      spin->setKeyboardTracking(false);
      connect(spin, &QSpinBox::valueChanged, this, edited);
      editor_ = spin;
      parts_ = {spin};
      break;
    }
    case Type::Double: {
      auto* spin = makeDoubleSpin(d, unit);
      if (unsetAllowed_) {
        spin->setMinimum(spin->minimum() - spin->singleStep());
        spin->setSpecialValueText(tr("not set"));
        spin->setValue(spin->minimum());
      }
      connect(spin, &QDoubleSpinBox::valueChanged, this, edited);
      editor_ = spin;
      parts_ = {spin};
      break;
    }
    case Type::String: {
      auto* line = new QLineEdit;
      connect(line, &QLineEdit::textEdited, this, edited);
      editor_ = line;
      parts_ = {line};
      break;
    }
    case Type::Path: {
      auto* box = new QWidget;
      auto* row = new QHBoxLayout(box);
      row->setContentsMargins(0, 0, 0, 0);
      auto* line = new QLineEdit;
      auto* browse = new QToolButton;
      browse->setText(QStringLiteral("…"));
      browse->setToolTip(tr("Choose a file or folder"));
      row->addWidget(line, 1);
      row->addWidget(browse);
      connect(line, &QLineEdit::textEdited, this, edited);
      connect(browse, &QToolButton::clicked, this, [this, line] {
        const QString chosen = QFileDialog::getOpenFileName(editor_, qs(descriptor_.label));
        if (chosen.isEmpty()) return;
        line->setText(chosen);
        markEdited();
      });
      editor_ = box;
      parts_ = {line};
      break;
    }
    case Type::Enum: {
      auto* combo = new QComboBox;
      for (const auto& c : d.choices) combo->addItem(qs(c));
      connect(combo, &QComboBox::currentIndexChanged, this, edited);
      editor_ = combo;
      parts_ = {combo};
      break;
    }
    case Type::Vec3:
    case Type::Pose: {
      auto* box = new QWidget;
      auto* grid = new QGridLayout(box);  // pose: position on the first row, rotation below
      grid->setContentsMargins(0, 0, 0, 0);
      const int n = d.type == Type::Vec3 ? 3 : 6;
      for (int i = 0; i < n; ++i) {
        params::Descriptor element = d;
        QString suffix = unit;
        if (d.type == Type::Pose) {
          element = params::real("x");
          element.stepBy(i < 3 ? 0.001 : 1.0);
          suffix = i < 3 ? QStringLiteral("m") : QStringLiteral("°");
        }
        auto* spin = makeDoubleSpin(element, suffix);
        // A pose shown with a coarse step must still keep what was loaded (um, 1e-6 deg).
        if (d.type == Type::Pose) spin->setDecimals(6);
        static const char* names[] = {QT_TR_NOOP("x"),    QT_TR_NOOP("y"),     QT_TR_NOOP("z"),
                                       QT_TR_NOOP("roll"), QT_TR_NOOP("pitch"), QT_TR_NOOP("yaw")};
        spin->setPrefix(tr(names[d.type == Type::Vec3 ? i % 3 : i]) + " ");
        connect(spin, &QDoubleSpinBox::valueChanged, this, edited);
        grid->addWidget(spin, i / 3, i % 3);
        parts_.push_back(spin);
      }
      editor_ = box;
      break;
    }
    case Type::List: {
      auto* line = new QLineEdit;
      const bool scalar = !d.children.empty() && isScalar(d.children.front().type);
      line->setPlaceholderText(scalar ? tr("values separated by commas") : tr("JSON list"));
      connect(line, &QLineEdit::textEdited, this, edited);
      editor_ = line;
      parts_ = {line};
      break;
    }
    case Type::Group: {
      auto* box = new QGroupBox(qs(d.label));
      auto* form = new QFormLayout(box);
      for (const auto& child : d.children) {
        children_.push_back(
            std::make_unique<FieldEditor>(child, path_ + "." + child.key, [this] { markEdited(); }));
        children_.back()->addTo(form);
      }
      editor_ = box;
      break;
    }
  }
  editor_->setToolTip(tip.isEmpty() ? editor_->toolTip() : tip);
  editor_->setObjectName(qs(path_));
}

void FieldEditor::addTo(QFormLayout* layout) {
  layout_ = layout;
  container_ = new QWidget;
  auto* column = new QVBoxLayout(container_);
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(2);
  column->addWidget(editor_);
  message_ = new QLabel;
  message_->setObjectName(qs(path_ + ":message"));
  message_->setStyleSheet("color: #c0392b;");
  message_->setWordWrap(true);
  message_->hide();
  column->addWidget(message_);
  if (descriptor_.type == Type::Group) {
    layout->addRow(container_);
  } else {
    QString text = qs(descriptor_.label.empty() ? descriptor_.key : descriptor_.label);
    if (descriptor_.required) text += " *";
    label_ = new QLabel(text);
    label_->setToolTip(qs(descriptor_.doc));
    layout->addRow(label_, container_);
  }
}

void FieldEditor::setValue(const Json& given) {
  loading_ = true;
  explicit_ = !given.is_null();
  const auto& d = descriptor_;
  const Json v = given.is_null() ? d.defaultValue : given;
  switch (d.type) {
    case Type::Bool:
      static_cast<QCheckBox*>(parts_[0])->setChecked(v.is_boolean() && v.get<bool>());
      break;
    case Type::Int: {
      auto* spin = static_cast<QSpinBox*>(parts_[0]);
      if (unsetAllowed_ && !v.is_number()) {
        spin->setValue(spin->minimum());
        break;
      }
      const int n = v.is_number() ? static_cast<int>(v.get<double>()) : 0;
      if (n < spin->minimum()) spin->setMinimum(n);
      if (n > spin->maximum()) spin->setMaximum(n);
      spin->setValue(n);
      break;
    }
    case Type::Double: {
      auto* spin = static_cast<QDoubleSpinBox*>(parts_[0]);
      if (unsetAllowed_ && !v.is_number())
        spin->setValue(spin->minimum());
      else
        setSpin(spin, v.is_number() ? v.get<double>() : 0.0);
      break;
    }
    case Type::String:
    case Type::Path:
      static_cast<QLineEdit*>(parts_[0])->setText(v.is_string() ? qs(v.get<std::string>()) : "");
      break;
    case Type::Enum: {
      auto* combo = static_cast<QComboBox*>(parts_[0]);
      const QString s = v.is_string() ? qs(v.get<std::string>()) : QString();
      int index = s.isEmpty() ? 0 : combo->findText(s);
      if (index < 0) {  // keep an unknown loaded value visible so its message makes sense
        combo->addItem(s);
        index = combo->count() - 1;
      }
      combo->setCurrentIndex(index);
      break;
    }
    case Type::Vec3:
      for (int i = 0; i < 3; ++i) {
        const bool ok = v.is_array() && v.size() == 3 && v[i].is_number();
        setSpin(static_cast<QDoubleSpinBox*>(parts_[i]), ok ? v[i].get<double>() : 0.0);
      }
      break;
    case Type::Pose: {
      const Json p = v.is_object() ? v.value("position", Json()) : Json();
      const Json r = v.is_object() ? v.value("rpy", Json()) : Json();
      for (int i = 0; i < 3; ++i) {
        const bool okP = p.is_array() && p.size() == 3 && p[i].is_number();
        const bool okR = r.is_array() && r.size() == 3 && r[i].is_number();
        setSpin(static_cast<QDoubleSpinBox*>(parts_[i]), okP ? p[i].get<double>() : 0.0);
        setSpin(static_cast<QDoubleSpinBox*>(parts_[i + 3]),
                okR ? r[i].get<double>() * kDegPerRad : 0.0);
      }
      break;
    }
    case Type::List:
      static_cast<QLineEdit*>(parts_[0])->setText(listToText(d, v));
      break;
    case Type::Group:
      for (auto& child : children_) {
        child->setValue(given.is_object() ? given.value(child->descriptor().key, Json()) : Json());
        explicit_ = explicit_ || child->explicit_;
      }
      break;
  }
  loading_ = false;
}

std::optional<Json> FieldEditor::value() const {
  const auto& d = descriptor_;
  const bool present = explicit_ || !d.defaultValue.is_null();
  switch (d.type) {
    case Type::Bool:
      if (!present) return std::nullopt;
      return static_cast<QCheckBox*>(parts_[0])->isChecked();
    case Type::Int: {
      const auto* spin = static_cast<QSpinBox*>(parts_[0]);
      if (unsetAllowed_) {
        if (spin->value() == spin->minimum()) return std::nullopt;
        return spin->value();
      }
      if (!present) return std::nullopt;
      return spin->value();
    }
    case Type::Double: {
      const auto* spin = static_cast<QDoubleSpinBox*>(parts_[0]);
      if (unsetAllowed_) {
        if (spin->value() == spin->minimum()) return std::nullopt;
        return spin->value();
      }
      if (!present) return std::nullopt;
      return spin->value();
    }
    case Type::String:
    case Type::Path: {
      const QString s = static_cast<QLineEdit*>(parts_[0])->text();
      if (s.isEmpty() && d.defaultValue.is_null() && !explicit_) return std::nullopt;
      return s.toStdString();
    }
    case Type::Enum: {
      if (!present) return std::nullopt;
      const QString s = static_cast<QComboBox*>(parts_[0])->currentText();
      if (s.isEmpty()) return std::nullopt;
      return s.toStdString();
    }
    case Type::Vec3: {
      if (!present) return std::nullopt;
      Json out = Json::array();
      for (auto* w : parts_) out.push_back(static_cast<QDoubleSpinBox*>(w)->value());
      return out;
    }
    case Type::Pose: {
      if (!present) return std::nullopt;
      Json p = Json::array(), r = Json::array();
      for (int i = 0; i < 3; ++i) {
        p.push_back(static_cast<QDoubleSpinBox*>(parts_[i])->value());
        r.push_back(static_cast<QDoubleSpinBox*>(parts_[i + 3])->value() / kDegPerRad);
      }
      return Json{{"position", p}, {"rpy", r}};
    }
    case Type::List: {
      const QString text = static_cast<QLineEdit*>(parts_[0])->text();
      if (text.trimmed().isEmpty() && d.defaultValue.is_null() && !explicit_) return std::nullopt;
      auto parsed = textToList(d, text);
      if (!parsed) return d.defaultValue.is_null() ? std::nullopt : std::optional(d.defaultValue);
      return parsed;
    }
    case Type::Group: {
      Json out = Json::object();
      for (const auto& child : children_)
        if (auto v = child->value()) out[child->descriptor().key] = *v;
      if (out.empty() && !present) return std::nullopt;
      return out;
    }
  }
  return std::nullopt;
}

std::vector<params::Issue> FieldEditor::parseIssues() const {
  std::vector<params::Issue> out;
  if (descriptor_.type == Type::List) {
    const QString text = static_cast<QLineEdit*>(parts_[0])->text();
    if (!text.trimmed().isEmpty() && !textToList(descriptor_, text))
      out.push_back({path_, tr("cannot be read as a list: %1").arg(text).toStdString()});
  }
  for (const auto& child : children_) {
    auto more = child->parseIssues();
    out.insert(out.end(), more.begin(), more.end());
  }
  return out;
}

void FieldEditor::showMessages(const std::vector<std::string>& messages) {
  if (!message_) return;
  QStringList lines;
  for (const auto& m : messages) lines << qs(m);
  message_->setText(lines.join('\n'));
  message_->setVisible(!lines.isEmpty());
  editor_->setProperty("invalid", !lines.isEmpty());
}

void FieldEditor::setAdvancedVisible(bool show) {
  if (layout_ && container_ && descriptor_.advanced) layout_->setRowVisible(container_, show);
  for (auto& child : children_) child->setAdvancedVisible(show);
}

}  // namespace pdk::gui
