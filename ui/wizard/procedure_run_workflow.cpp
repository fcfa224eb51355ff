#include "ui/wizard/procedure_run_workflow.h"

#include "core/campaign/campaign_checks.h"
#include "core/campaign/campaign_parts.h"
#include "core/plan/acceptance_include.h"
#include "core/plan/parameter_lists.h"
#include "core/session/equipment_trace.h"
#include "core/units/utc_time.h"
#include "ui/jog/jog_controller.h"
#include "ui/liveview/live_acquisition.h"
#include "ui/log/event_log.h"
#include "ui/report/report_naming.h"
#include "ui/wizard/operator_session.h"
#include "ui/wizard/unit_folders.h"
#include "ui/wizard/wizard_memory.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QLocale>
#include <QRegularExpression>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <chrono>
#include <exception>
#include <stdexcept>

namespace starbench::ui {
namespace {

constexpr std::size_t kProblemsShown = 5;

// The key acceptance's include list is remembered by, beside the fields' texts.
const QString kIncludeKey = QStringLiteral("acceptance.include");

// Whether a field belongs to a plan of these parts: its part's, the seed, and the
// short-travel order where positions are random (te-single, lsfe).
bool isFieldOf(const PlannerField &field, const std::vector<Procedure> &parts)
{
    const auto has = [&](Procedure part) { return std::find(parts.begin(), parts.end(), part) != parts.end(); };
    if (field.part)
        return has(*field.part);
    if (field.key == QLatin1String("optimise_order"))
        return has(Procedure::TeSingle) || has(Procedure::Lsfe);
    return true;
}

// Every field a plan of `procedure` can use: acceptance's with all it can include.
std::vector<const PlannerField *> offeredFields(Procedure procedure)
{
    PlanParameters widest;
    widest.procedure = procedure;
    if (procedure == Procedure::Acceptance)
        widest.acceptance_include.assign(kAcceptanceIncludable.begin(), kAcceptanceIncludable.end());
    const std::vector<Procedure> parts = partsOf(widest);
    std::vector<const PlannerField *> fields;
    for (const PlannerField &field : plannerFields())
        if (isFieldOf(field, parts))
            fields.push_back(&field);
    return fields;
}

} // namespace

ProcedureRunWorkflow::ProcedureRunWorkflow(Procedure procedure, WizardContext &context, QObject *parent)
    : QObject(parent), procedure_(procedure), context_(context),
      camera_(CameraModel::fromFieldOfView(Angle::degrees(context.instrument.field_of_view_deg),
                                           context.instrument.width_px, context.instrument.height_px)),
      log_(new EventLog(this)), fields_(offeredFields(procedure)), run_(new WizardRun(context, this))
{
    connect(&check_watcher_, &QFutureWatcher<BenchCheckResult>::finished, this, [this] {
        bench_check_ = check_watcher_.result();
        emit benchCheckFinished();
    });
    connectRun();
    parameters_.procedure = procedure;
    parameters_.seed = context.seed;
    const double pixel_angle_arcsec = pixelScaleOf(context.instrument).pixelAngle().inArcseconds();
    for (const PlannerField *field : fields_) {
        texts_.insert(field->key, field->format(parameters_));
        if (isTypedAsAngle(field->key)) {
            const AngleFieldText angle(parseRealText(texts_.value(field->key)).value_or(0.0), pixel_angle_arcsec);
            angle_fields_.insert(field->key, angle);
            texts_[field->key] = angle.shownText();
        }
    }
    if (context.memory) {
        const WizardMemory memory(*context.memory);
        identity_ = memory.identity();
        const QMap<QString, QString> remembered = memory.parameterTexts(procedure);
        if (procedure == Procedure::Acceptance && remembered.contains(kIncludeKey)) {
            try {
                included_ = parseAcceptanceIncludeList(remembered.value(kIncludeKey).toStdString());
            } catch (const std::invalid_argument &) {
                included_.clear();  // a list no longer taken is dropped, as a field's text is
            }
        }
        for (auto it = remembered.cbegin(); it != remembered.cend(); ++it) {
            if (!texts_.contains(it.key()))
                continue;
            PlanParameters scratch;
            QString equivalent;
            if (parseField(*findPlannerField(it.key()), it.value(), scratch, equivalent).isEmpty())
                texts_[it.key()] = it.value();
        }
    }
    if (context.operator_session)
        identity_.operator_name = context.operator_session->name();
    rebuildPreview();
}

void ProcedureRunWorkflow::connectRun()
{
    connect(run_, &WizardRun::started, this, &ProcedureRunWorkflow::runStarted);
    connect(run_, &WizardRun::ended, this, &ProcedureRunWorkflow::runFinished);
}

QString ProcedureRunWorkflow::identityProblemOf(const UnitIdentity &identity) const
{
    if (QString problem = IdentityRules::serialProblem(identity.serial); !problem.isEmpty())
        return problem;
    if (QString problem = UnitFolders::nameProblem(tr("serial"), identity.serial); !problem.isEmpty())
        return problem;
    if (!identity.model.isEmpty())
        return UnitFolders::nameProblem(tr("model"), identity.model);
    return {};
}

ProcedureRunWorkflow::~ProcedureRunWorkflow()
{
    check_watcher_.waitForFinished();  // it uses the bench
    if (live_)
        live_->stop();
}

void ProcedureRunWorkflow::startBenchCheck()
{
    if (check_watcher_.isRunning())
        return;
    bench_check_.reset();
    hal::Bench &bench = context_.bench;
    BenchCheckOptions options;
    options.max_link_loss_share = context_.max_link_loss_share;
    check_watcher_.setFuture(QtConcurrent::run([&bench, options] { return BenchCheck::run(bench, options); }));
}

LabStatus ProcedureRunWorkflow::readLab() const
{
    return judgeLab(*context_.bench.environment, context_.run_options.lab);
}

void ProcedureRunWorkflow::setIdentity(const UnitIdentity &identity)
{
    identity_ = identity;
    if (context_.operator_session)
        identity_.operator_name = context_.operator_session->name();
    emit identityChanged();
}

LiveAcquisition &ProcedureRunWorkflow::liveAcquisition()
{
    if (!live_) {
        live_ = new LiveAcquisition(*context_.bench.star_sensor, this);
        connect(live_, &LiveAcquisition::frameReady, this, &ProcedureRunWorkflow::alignmentChanged);
    }
    return *live_;
}

JogController &ProcedureRunWorkflow::jog()
{
    if (!jog_) {
        // The detector as the plan sees it (no device call: a sensor that does not answer
        // fails the bench check, not the wizard's construction).
        hal::SensorInfo sensor;
        sensor.width_px = context_.instrument.width_px;
        sensor.height_px = context_.instrument.height_px;
        sensor.field_of_view_deg = context_.instrument.field_of_view_deg;
        jog_ = new JogController(*context_.bench.turntable, sensor, *log_, this);
    }
    return *jog_;
}

void ProcedureRunWorkflow::startAlignment()
{
    jog();
    try {
        context_.bench.star_simulator->setMode(hal::StarSimulatorMode::SingleStar);
        context_.bench.star_simulator->setStarOn(true);
        alignment_problem_.clear();
    } catch (const std::exception &e) {
        alignment_problem_ = tr("The star simulator refused the single star: %1").arg(QString::fromUtf8(e.what()));
    }
    liveAcquisition().start();
}

void ProcedureRunWorkflow::stopAlignment()
{
    if (live_)
        live_->stop();
}

std::optional<StarOffset> ProcedureRunWorkflow::starOffset() const
{
    if (!live_ || !live_->lastFrame().spot)
        return std::nullopt;
    const SpotMeasurement &spot = *live_->lastFrame().spot;
    return offsetFromPrincipalPoint(camera_, {spot.x_px, spot.y_px});
}

bool ProcedureRunWorkflow::centreStar()
{
    if (!live_ || !live_->lastFrame().spot) {
        alignment_problem_ = tr("No star in the live view yet: light the star and wait for a frame.");
        emit alignmentChanged();
        return false;
    }
    const SpotMeasurement &spot = *live_->lastFrame().spot;
    hal::TurntablePosition target;
    try {
        target = centringTarget(camera_, jog().status().position, {spot.x_px, spot.y_px});
    } catch (const std::exception &e) {
        alignment_problem_ = tr("Cannot centre the star: %1").arg(QString::fromUtf8(e.what()));
        emit alignmentChanged();
        return false;
    }
    const bool moved = jog().moveTo(target);
    alignment_problem_ = moved ? QString()
                               : tr("The turntable refused the move to rotation %1°, tilt %2°.")
                                     .arg(target.rotation_deg, 0, 'f', 4)
                                     .arg(target.tilt_deg, 0, 'f', 4);
    emit alignmentChanged();
    return moved;
}

QString ProcedureRunWorkflow::setParameter(const QString &name, const QString &text)
{
    if (!texts_.contains(name))
        return tr("unknown parameter %1").arg(name);
    texts_[name] = text;
    rebuildPreview();
    return field_problems_.value(name);
}

std::vector<const PlannerField *> ProcedureRunWorkflow::parameterFields() const
{
    PlanParameters chosen;
    chosen.procedure = procedure_;
    chosen.acceptance_include = included_;
    const std::vector<Procedure> parts = partsOf(chosen);
    std::vector<const PlannerField *> used;
    for (const PlannerField *field : fields_)
        if (isFieldOf(*field, parts))
            used.push_back(field);
    return used;
}

bool ProcedureRunWorkflow::isParameterUsed(const QString &name) const
{
    const std::vector<const PlannerField *> used = parameterFields();
    return std::any_of(used.begin(), used.end(), [&](const PlannerField *field) { return field->key == name; });
}

bool ProcedureRunWorkflow::isIncluded(Procedure part) const
{
    return std::find(included_.begin(), included_.end(), part) != included_.end();
}

void ProcedureRunWorkflow::setIncluded(Procedure part, bool included)
{
    if (procedure_ != Procedure::Acceptance)
        throw std::invalid_argument("wizard: only acceptance includes other procedures");
    if (!isAcceptanceIncludable(part))
        throw std::invalid_argument("wizard: acceptance cannot include " + procedureName(part));
    if (included == isIncluded(part))
        return;
    std::vector<Procedure> next;
    for (Procedure p : kAcceptanceIncludable)
        if (p == part ? included : isIncluded(p))
            next.push_back(p);
    included_ = std::move(next);
    rebuildPreview();
}

QString ProcedureRunWorkflow::setAcquisitionWindow(const QString &text)
{
    bool ok = false;
    const int px = text.trimmed().toInt(&ok);
    if (!ok)
        return tr("the acquisition window must be a whole number of pixels, got \"%1\"").arg(text);
    RunOptions options = context_.run_options;
    options.acquisition_window_px = px;
    try {
        validateRunOptions(options);
    } catch (const std::invalid_argument &) {
        return tr("the acquisition window must be between %1 and %2 px, got %3")
            .arg(options.window_px)
            .arg(kMaxAcquisitionWindowPx)
            .arg(px);
    }
    context_.run_options = options;
    return {};
}

QString ProcedureRunWorkflow::parseField(const PlannerField &field, const QString &text, PlanParameters &parameters,
                                    QString &equivalent) const
{
    const auto angle = angle_fields_.constFind(field.key);
    if (angle == angle_fields_.cend())
        return field.parse(parameters, text);
    QString why;
    const std::optional<double> px = angle->pixels(text, why);
    if (!px)
        return why;
    equivalent = pixelEquivalentText(*px);
    return field.parse(parameters, QString::number(*px, 'g', QLocale::FloatingPointShortest));
}

void ProcedureRunWorkflow::rebuildPreview()
{
    PlanParameters parameters;
    parameters.procedure = procedure_;
    parameters.seed = context_.seed;
    parameters.acceptance_include = included_;
    field_problems_.clear();
    equivalents_.clear();
    QString blocking;  // the first problem of a field the plan uses
    const std::vector<Procedure> parts = partsOf(parameters);
    PlanParameters scratch;
    for (const PlannerField *field : fields_) {
        // A part not included keeps its defaults in the plan, as the command line's does:
        // its field is checked on a copy.
        const bool used = isFieldOf(*field, parts);
        if (!used)
            scratch = parameters;
        QString equivalent;
        const QString why = parseField(*field, texts_.value(field->key), used ? parameters : scratch, equivalent);
        if (!equivalent.isEmpty())
            equivalents_.insert(field->key, equivalent);
        if (!why.isEmpty()) {
            field_problems_.insert(field->key, QStringLiteral("%1: %2").arg(field->key, why));
            if (used && blocking.isEmpty())
                blocking = field_problems_.value(field->key);
        }
    }
    preview_.reset();
    plan_problem_.clear();
    if (!blocking.isEmpty()) {
        plan_problem_ = blocking;
    } else {
        parameters_ = parameters;
        try {
            preview_ = prepareRun(parameters, context_.instrument, context_.bench.measurement_problem);
        } catch (const std::exception &e) {
            plan_problem_ = QString::fromUtf8(e.what());
        }
        if (preview_ && !preview_->dry_run.ok) {
            QStringList lines;
            const auto &problems = preview_->dry_run.problems;
            for (std::size_t i = 0; i < problems.size() && i < kProblemsShown; ++i)
                lines << QString::fromStdString(problems[i].message);
            if (problems.size() > kProblemsShown)
                lines << tr("... and %1 more").arg(problems.size() - kProblemsShown);
            plan_problem_ = tr("The dry run rejects the plan: %1").arg(lines.join(QStringLiteral("; ")));
        }
    }
    emit previewChanged();
}

QString ProcedureRunWorkflow::planProblem() const
{
    return plan_problem_;
}

QString ProcedureRunWorkflow::newSessionPath() const
{
    const QDateTime utc = run_started_utc_.isValid() ? run_started_utc_ : QDateTime::currentDateTimeUtc();
    return UnitFolders::sessionPath(context_.sessions_folder, identity_.model, identity_.serial,
                                    QString::fromStdString(procedureName(procedure_)),
                                    std::chrono::system_clock::time_point(std::chrono::milliseconds(utc.toMSecsSinceEpoch())));
}

QString ProcedureRunWorkflow::proposedReportPath() const
{
    const QString session = run_->sessionPath();
    const QString folder = !context_.reports_folder.isEmpty() ? context_.reports_folder
                           : !session.isEmpty()              ? QFileInfo(session).absolutePath()
                                                             : context_.sessions_folder;
    return QDir(folder).filePath(reportFileName(identity_.model, identity_.serial, QString::fromStdString(procedureName(procedure_)),
                                                run_started_utc_) +
                                 QStringLiteral(".pdf"));
}

QString ProcedureRunWorkflow::checkEquipment()
{
    equipment_.clear();
    equipment_events_.clear();
    const QStringList entries =
        identity_.registered_equipment.split(QRegularExpression(QStringLiteral("[\\s,]+")), Qt::SkipEmptyParts);
    if (entries.isEmpty())
        return {};
    if (!context_.registered_equipment || !context_.expired_equipment)
        return tr("This workstation cannot read the archive's equipment registry.");
    std::vector<CalibratedEquipment> items;
    std::vector<std::string> registry_events;
    try {
        items = context_.registered_equipment(entries, registry_events);
    } catch (const std::exception &e) {
        return tr("Equipment: %1").arg(QString::fromUtf8(e.what()));
    }
    std::vector<EventRecord> events;
    for (const std::string &text : registry_events)
        events.push_back(EventRecord{0.0, {}, EventLevel::Info, text});
    const std::vector<CalibratedEquipment> expired = context_.expired_equipment(items);
    if (!expired.empty()) {
        if (!identity_.allow_expired_equipment) {
            QStringList names;
            for (const CalibratedEquipment &item : expired)
                names << QString::fromStdString(expiredEquipmentItem(item));
            return tr("Refused at the bench check: equipment past its calibration due date: %1. Recalibrate it, "
                      "or allow expired equipment to run anyway (the session records that it was allowed).")
                .arg(names.join(QStringLiteral(", ")));
        }
        events.push_back(EventRecord{0.0, {}, EventLevel::Warning, expiredAllowedEvent(expired)});
    }
    equipment_ = std::move(items);
    equipment_events_ = std::move(events);
    return {};
}

bool ProcedureRunWorkflow::startRun()
{
    run_problem_.clear();
    if (context_.operator_session)
        identity_.operator_name = context_.operator_session->name();
    if (!benchCheckPassed())
        run_problem_ = tr("The bench check has not passed.");
    else if (context_.operator_session && !context_.operator_session->isSignedIn())
        run_problem_ = tr("Nobody is signed in: sign in (File > Sign in) before a test.");
    else if (!identityProblem().isEmpty())
        run_problem_ = identityProblem();
    else if (!planAccepted() || !preview_)
        run_problem_ = planProblem();
    else
        run_problem_ = checkEquipment();
    if (!run_problem_.isEmpty())
        return false;
    stopAlignment();
    try {
        run_started_utc_ = QDateTime::currentDateTimeUtc();
        const QString path = newSessionPath();
        if (!QDir().mkpath(QFileInfo(path).absolutePath()))
            throw std::invalid_argument(
                tr("cannot create the unit's folder %1").arg(QFileInfo(path).absolutePath()).toStdString());
        SessionIdentity identity = IdentityRules::sessionIdentity(
            identity_, context_.software_version, run_started_utc_.toString(Qt::ISODate).toStdString());
        identity.equipment.insert(identity.equipment.end(), equipment_.begin(), equipment_.end());
        std::vector<EventRecord> events = equipment_events_;
        if (context_.operator_session && context_.operator_session->current())
            events.push_back(EventRecord{0.0, {}, EventLevel::Info,
                                         operatorSignInEventText(*context_.operator_session->current())});
        run_->start(preview_->plan, identity, identity_.notes, path, events);
        if (context_.memory) {
            QMap<QString, QString> remembered = texts_;
            if (procedure_ == Procedure::Acceptance)
                remembered.insert(kIncludeKey, QString::fromStdString(acceptanceIncludeListText(included_)));
            WizardMemory(*context_.memory).rememberRun(procedure_, identity_, remembered);
        }
    } catch (const std::exception &e) {
        run_problem_ = tr("The run did not start: %1").arg(QString::fromUtf8(e.what()));
        return false;
    }
    return true;
}

QString ProcedureRunWorkflow::resumeRun(ResumableRun recorded)
{
    if (!recorded.session)
        return tr("There is no session to resume.");
    const SessionIdentity &id = recorded.session->header().identity;
    identity_.serial = QString::fromStdString(id.uut_serial);
    identity_.model = QString::fromStdString(id.uut_model);
    identity_.operator_name = QString::fromStdString(id.operator_name);
    identity_.firmware = QString::fromStdString(id.uut_firmware);
    identity_.notes.clear();
    run_started_utc_ = QDateTime::fromString(QString::fromStdString(id.created_utc), Qt::ISODate);
    emit identityChanged();
    try {
        run_->resume(std::move(recorded));
    } catch (const std::exception &e) {
        run_problem_ = tr("The run did not resume: %1").arg(QString::fromUtf8(e.what()));
        return run_problem_;
    }
    return {};
}

QString ProcedureRunWorkflow::nextUnitProblem(const QString &serial) const
{
    UnitIdentity next = identity_;
    next.serial = serial.trimmed();
    return identityProblemOf(next);
}

QString ProcedureRunWorkflow::startNextUnit(const QString &serial)
{
    if (!run_->hasEnded())
        return tr("The run of unit %1 has not ended yet.").arg(identity_.serial);
    UnitIdentity next = identity_;
    next.serial = serial.trimmed();
    next.notes.clear();
    if (const QString problem = identityProblemOf(next); !problem.isEmpty())
        return problem;
    // What would keep the next run from starting is said before the current one is let go.
    if (!benchCheckPassed())
        return tr("This wizard has made no bench check (a resumed run): open a new test for the next unit.");
    if (context_.operator_session && !context_.operator_session->isSignedIn())
        return tr("Nobody is signed in: sign in (File > Sign in) before a test.");
    if (!planAccepted() || !preview_)
        return planProblem();
    earlier_units_ = testedUnits();
    WizardRun *previous = run_;
    run_ = new WizardRun(context_, this);
    connectRun();
    identity_ = next;
    emit identityChanged();
    emit runReplaced();
    previous->deleteLater();  // after the pages have let go of it
    if (!startRun())
        return run_problem_;
    return {};
}

std::vector<ProcedureRunWorkflow::TestedUnit> ProcedureRunWorkflow::testedUnits() const
{
    std::vector<TestedUnit> units = earlier_units_;
    if (run_->isStarted()) {
        TestedUnit current{identity_.serial, run_->sessionPath(), std::nullopt, run_->resultSaved()};
        if (run_->result())
            current.verdict = unitVerdictOf(*run_->result());
        units.push_back(current);
    }
    return units;
}

} // namespace starbench::ui
