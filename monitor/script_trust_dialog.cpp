#include "monitor/script_trust_dialog.hpp"

#include <QDialogButtonBox>
#include <QFontDatabase>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace pdk::monitor {

ScriptTrustDialog::ScriptTrustDialog(const QString& archive, const QString& script,
                                     const QString& sha256, QWidget* parent)
    : QDialog(parent) {
  setWindowTitle(tr("Run the archive's pipeline script?"));
  auto* layout = new QVBoxLayout(this);
  auto* explanation = new QLabel(
      tr("<b>%1</b> holds a pipeline script, <tt>pipeline.py</tt>. It runs with your rights, "
         "like any program: trust it only when you have read it and know where the archive "
         "comes from. A changed script has another SHA-256 and is asked about again.")
          .arg(archive.toHtmlEscaped()),
      this);
  explanation->setWordWrap(true);
  layout->addWidget(explanation);
  sha_ = new QLabel(sha256, this);
  sha_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  sha_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  layout->addWidget(new QLabel(tr("SHA-256 of pipeline.py:"), this));
  layout->addWidget(sha_);
  script_ = new QPlainTextEdit(script, this);
  script_->setReadOnly(true);
  script_->setLineWrapMode(QPlainTextEdit::NoWrap);
  script_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  script_->setMinimumSize(640, 360);
  layout->addWidget(script_, 1);
  auto* buttons = new QDialogButtonBox(this);
  trust_ = buttons->addButton(tr("Trust and run"), QDialogButtonBox::AcceptRole);
  cancel_ = buttons->addButton(QDialogButtonBox::Cancel);
  cancel_->setDefault(true);  // Enter must not run code
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

QString ScriptTrustDialog::shownScript() const { return script_->toPlainText(); }
QString ScriptTrustDialog::shownSha256() const { return sha_->text(); }

}  // namespace pdk::monitor
