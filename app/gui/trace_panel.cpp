#include "app/gui/trace_panel.hpp"

#include <QEvent>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QSplitter>
#include <QTextBrowser>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "app/gui/trace_labels.hpp"
#include "app/gui/verdict.hpp"

namespace sitewalk::gui {
namespace {
// Item data roles.
constexpr int kDetailRole = Qt::UserRole + 1;  // full text (HTML)
constexpr int kImageRole = Qt::UserRole + 2;   // index into images_, or -1
constexpr int kFrameRole = Qt::UserRole + 3;   // frame id, or 0

QString esc(const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); }

QString clauseHtml(const core::ClauseRecord& c) {
    return QStringLiteral("<h3>%1</h3><p><i>%2 %3</i></p><p>%4</p>")
        .arg(esc(c.clause_id), esc(c.section), esc(c.title), esc(c.text).replace('\n', "<br>"));
}
}  // namespace

// A frame step's image, fitted to the room it has, with its box drawn at that size.
class TraceImage : public QWidget {
public:
    explicit TraceImage(QWidget* parent) : QWidget(parent) {
        setMinimumSize(160, 120);
        setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Preferred);
    }
    void setFrame(const QImage& image, const std::optional<HazardBox>& box) {
        image_ = image;
        box_ = box;
        update();
    }
    const QImage& image() const { return image_; }
    QRect frameRect() const {
        if (image_.isNull()) return {};
        const QSize fitted = image_.size().scaled(size(), Qt::KeepAspectRatio);
        return {QPoint((width() - fitted.width()) / 2, (height() - fitted.height()) / 2), fitted};
    }
    QSize sizeHint() const override { return {360, 270}; }

protected:
    void paintEvent(QPaintEvent*) override {
        if (image_.isNull()) return;
        QPainter p(this);
        p.setRenderHint(QPainter::SmoothPixmapTransform);
        const QRect target = frameRect();
        p.drawImage(target, image_);
        if (box_) paintHazardBox(p, QRectF(target), *box_);
    }

private:
    QImage image_;
    std::optional<HazardBox> box_;
};

TracePanel::TracePanel(QWidget* parent) : QWidget(parent) {
    tree_ = new QTreeWidget(this);
    tree_->setColumnCount(2);
    tree_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    tree_->setAlternatingRowColors(true);
    tree_->setObjectName("traceTree");
    detail_ = new QTextBrowser(this);
    detail_->setObjectName("traceDetail");
    detail_->setOpenExternalLinks(false);
    image_ = new TraceImage(this);
    image_->setObjectName("traceImage");
    image_->hide();
    placeholder_ = new QLabel(this);
    placeholder_->setWordWrap(true);
    placeholder_->setAlignment(Qt::AlignCenter);

    below_ = new QSplitter(Qt::Horizontal, this);
    below_->addWidget(detail_);
    below_->addWidget(image_);
    below_->setCollapsible(1, false);
    auto* split = new QSplitter(Qt::Vertical, this);
    split->addWidget(tree_);
    split->addWidget(below_);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(placeholder_);
    layout->addWidget(split, 1);

    connect(tree_, &QTreeWidget::currentItemChanged, this,
            [this](QTreeWidgetItem* item, QTreeWidgetItem*) { showDetail(item); });
    connect(tree_, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item, int) {
        const auto id = item->data(0, kFrameRole).toLongLong();
        if (id) emit frameActivated(id);
    });
    retranslate();
}

void TracePanel::retranslate() {
    tree_->setHeaderLabels({tr("Step"), tr("What it says")});
    placeholder_->setText(tree_->topLevelItemCount() == 0
                              ? tr("Select a report line, a finding or a frame to see where it came from.")
                              : QString());
    placeholder_->setVisible(tree_->topLevelItemCount() == 0);
}

void TracePanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        if (shown_finding_) {
            const auto f = *shown_finding_;
            showFinding(f, shown_entry_);
        } else if (shown_frame_) {
            const auto f = *shown_frame_;
            showFrame(f);
        }
        retranslate();
    }
    QWidget::changeEvent(event);
}

void TracePanel::clear() {
    shown_finding_.reset();
    shown_frame_.reset();
    tree_->clear();
    images_.clear();
    boxes_.clear();
    detail_->clear();
    image_->setFrame({}, std::nullopt);
    image_->hide();
    retranslate();
}

static QTreeWidgetItem* addItem(QTreeWidgetItem* parent, QTreeWidget* tree, const QString& label,
                                const QString& summary, const QString& detail, int image = -1,
                                core::Id frame = 0) {
    auto* item = parent ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(tree);
    item->setText(0, label);
    item->setText(1, summary.left(160).simplified());
    item->setToolTip(1, summary.left(600));
    item->setData(0, kDetailRole, detail);
    item->setData(0, kImageRole, image);
    item->setData(0, kFrameRole, static_cast<qlonglong>(frame));
    return item;
}

void TracePanel::addFrame(QTreeWidgetItem* parent, const core::FrameTrace& t, const QImage& image) {
    const FrameStepLabels L = frameStepLabels(t);
    const int slot = static_cast<int>(images_.size());
    images_.push_back(image);
    boxes_.push_back(hazardBox(t));
    QString where = tr("no pose recorded");
    if (t.frame.pose) {
        const auto p = t.frame.pose->translation();
        where = tr("map position (%1, %2) m").arg(p.x(), 0, 'f', 2).arg(p.y(), 0, 'f', 2);
    }
    const QString frame_summary = tr("Frame %1 at %2 s, %3").arg(t.frame.index).arg(t.frame.stamp.seconds(), 0, 'f', 1).arg(where);
    auto* frame = addItem(parent, tree_, L.frame, frame_summary,
                          QStringLiteral("<h3>%1</h3><p>%2</p><p>%3</p>")
                              .arg(L.frame, frame_summary.toHtmlEscaped(), esc(t.frame.image_path)),
                          slot, t.frame.id);
    // Reverse pipeline order, as an inspector reads it: verdict first, evidence last.
    if (t.override_) {
        addItem(frame, tree_, tr("Override"),
                tr("%1 by %2: %3").arg(QLatin1String(core::toString(t.override_->label)), esc(t.override_->who),
                                       QString::fromStdString(t.override_->reason)),
                tr("<p>A person set this frame to <b>%1</b>.</p><p>%2</p>")
                    .arg(esc(core::toString(t.override_->label)), esc(t.override_->reason)),
                slot, t.frame.id);
    }
    if (t.skip && !t.assessment) {
        addItem(frame, tree_, tr("Skipped"), skippedReason(),
                tr("<h3>Not analysed</h3><p>%1</p><p><i>Frame selection:</i> %2</p>")
                    .arg(skippedReason().toHtmlEscaped(), esc(t.skip->reason)),
                slot, t.frame.id);
    }
    if (t.assessment) {
        const auto& a = *t.assessment;
        QString cited;
        if (t.rules && a.cited_rule_id)
            for (const auto& r : t.rules->rules)
                if (r.id == *a.cited_rule_id) cited = QString::fromStdString(r.principle);
        const QString summary = a.status == core::AssessmentStatus::Failed
                                    ? tr("failed: %1").arg(QString::fromStdString(a.reason))
                                    : tr("%1, severity %2: %3").arg(QLatin1String(core::toString(a.label))).arg(a.severity).arg(QString::fromStdString(a.reason));
        addItem(frame, tree_, L.assessment, summary,
                tr("<h3>%1 Safety assessment</h3><p><b>%2</b>, severity %3 of 5</p><p>%4</p><p><i>Rule cited:</i> %5</p>")
                    .arg(L.assessment, esc(core::toString(a.label))).arg(a.severity).arg(esc(a.reason), cited.toHtmlEscaped()),
                slot, t.frame.id);
    }
    if (t.rules) {
        auto* rules = addItem(frame, tree_, L.rules, tr("%n rule(s)", nullptr, static_cast<int>(t.rules->rules.size())),
                              tr("<h3>%1 Regulation rules</h3>").arg(L.rules), slot, t.frame.id);
        int n = 0;
        for (const auto& r : t.rules->rules) {
            ++n;
            const QString label = QStringLiteral("%1.%2%3").arg(L.rules).arg(r.kind == core::SafetyLabel::Unsafe ? "u" : "s").arg(n);
            QString detail = tr("<h3>%1 (%2)</h3><p><b>Principle:</b> %3</p><p><b>Check:</b> %4</p><p><b>Cites:</b> %5</p>")
                                 .arg(label, esc(core::toString(r.kind)), esc(r.principle), esc(r.criterion))
                                 .arg(QString::fromStdString([&] {
                                          std::string s;
                                          for (const auto& c : r.clause_ids) s += (s.empty() ? "" : ", ") + c;
                                          return s;
                                      }()).toHtmlEscaped());
            if (!r.flags.empty()) detail += tr("<p><b>Flags:</b> %1</p>").arg(esc(r.flags));
            auto* rule = addItem(rules, tree_, label, QString::fromStdString(r.principle), detail, slot, t.frame.id);
            for (const auto& id : r.clause_ids)
                for (const auto& c : t.clauses)
                    if (c.clause_id == id)
                        addItem(rule, tree_, QString::fromStdString(c.clause_id), QString::fromStdString(c.text),
                                clauseHtml(c), slot, t.frame.id);
        }
    }
    if (t.retrieval) {
        auto* ret = addItem(frame, tree_, tr("Clauses"),
                            tr("%n clause(s) retrieved (%1)", nullptr, static_cast<int>(t.retrieval->clauses.size()))
                                .arg(QLatin1String(core::toString(t.retrieval->mode))),
                            tr("<h3>Retrieved clauses</h3><p><b>Query:</b> %1</p>").arg(esc(t.retrieval->query)),
                            slot, t.frame.id);
        for (const auto& rc : t.retrieval->clauses)
            for (const auto& c : t.clauses)
                if (c.clause_id == rc.clause_id)
                    addItem(ret, tree_, QString::fromStdString(c.clause_id),
                            tr("score %1: %2").arg(rc.score, 0, 'f', 2).arg(QString::fromStdString(c.text)),
                            clauseHtml(c), slot, t.frame.id);
    }
    if (t.caption)
        addItem(frame, tree_, L.caption, QString::fromStdString(t.caption->text),
                tr("<h3>%1 Scene description</h3><p>%2</p>").arg(L.caption, esc(t.caption->text)), slot,
                t.frame.id);
    addItem(frame, tree_, tr("Image"), QString::fromStdString(t.frame.image_path),
            tr("<p>Frame %1, %2 × %3 px</p>").arg(t.frame.index).arg(t.frame.width).arg(t.frame.height), slot,
            t.frame.id);
}

void TracePanel::showFinding(const FindingTraceResult& result, int entry_number) {
    clear();
    shown_finding_ = result;
    shown_entry_ = entry_number;
    if (!result.error.isEmpty()) {
        addItem(nullptr, tree_, tr("Error"), result.error, result.error.toHtmlEscaped());
        retranslate();
        return;
    }
    const auto& f = result.trace.finding;
    const QString label = reportEntryLabel(entry_number);
    QString detail = tr("<h3>%1 %2</h3><p>%3</p><p><b>Severity</b> %4, <b>category</b> %5, <b>status</b> %6</p>")
                         .arg(label, esc(f.title), esc(f.text))
                         .arg(f.severity)
                         .arg(esc(f.category), esc(core::toString(f.status)));
    if (!f.corrective_action.empty()) detail += tr("<p><b>Corrective action:</b> %1</p>").arg(esc(f.corrective_action));
    for (const auto& c : result.trace.clauses) detail += clauseHtml(c);
    auto* top = addItem(nullptr, tree_, label, QString::fromStdString(f.title), detail);
    for (std::size_t i = 0; i < result.trace.frames.size(); ++i)
        addFrame(top, result.trace.frames[i], i < result.images.size() ? result.images[i] : QImage());
    tree_->expandToDepth(1);
    tree_->setCurrentItem(top);
    retranslate();
}

void TracePanel::showFrame(const FrameTraceResult& result) {
    clear();
    shown_frame_ = result;
    if (!result.error.isEmpty()) {
        addItem(nullptr, tree_, tr("Error"), result.error, result.error.toHtmlEscaped());
        retranslate();
        return;
    }
    addFrame(nullptr, result.trace, result.image);
    tree_->expandToDepth(0);
    tree_->setCurrentItem(tree_->topLevelItem(0));
    retranslate();
}

void TracePanel::showDetail(QTreeWidgetItem* item) {
    if (!item) return;
    detail_->setHtml(item->data(0, kDetailRole).toString());
    if (const auto frame = item->data(0, kFrameRole).toLongLong()) emit frameShown(frame);
    const int slot = item->data(0, kImageRole).toInt();
    if (slot >= 0 && slot < static_cast<int>(images_.size()) && !images_[static_cast<std::size_t>(slot)].isNull()) {
        image_->setFrame(images_[static_cast<std::size_t>(slot)], boxes_[static_cast<std::size_t>(slot)]);
        image_->show();
        if (!image_placed_ && below_->width() > 0) {
            // Shown for the first time: the splitter would leave it only its minimum width.
            const int room = below_->width() - below_->handleWidth();
            const int wide = std::clamp(room * 2 / 5, image_->minimumWidth(), 480);
            below_->setSizes({room - wide, wide});
            image_placed_ = true;
        }
    } else {
        image_->setFrame({}, std::nullopt);
        image_->hide();
    }
}

QStringList TracePanel::labels() const {
    QStringList out;
    std::function<void(QTreeWidgetItem*)> walk = [&](QTreeWidgetItem* item) {
        out << item->text(0);
        for (int i = 0; i < item->childCount(); ++i) walk(item->child(i));
    };
    for (int i = 0; i < tree_->topLevelItemCount(); ++i) walk(tree_->topLevelItem(i));
    return out;
}

QString TracePanel::detailText() const { return detail_->toPlainText(); }
bool TracePanel::showsImage() const {
    return image_->isVisible() && !image_->image().isNull() && image_->frameRect().width() >= image_->minimumWidth() / 2;
}

QImage TracePanel::shownImage() const {
    if (!showsImage()) return {};
    return image_->grab(image_->frameRect()).toImage();
}

}  // namespace sitewalk::gui
