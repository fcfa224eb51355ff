#pragma once

// A starbench-simd process serving a whole bench (its three Modbus instruments and its star
// sensor) for the tests that run the real starbench against it, and the bench file that
// points at it. Needs STARBENCH_SIMD_EXECUTABLE from the test's target.
#include <QDeadlineTimer>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QStringList>
#include <QTemporaryDir>

#include <csignal>

namespace starbench::testing_support {

class SimdBench {
public:
    // Starts simd on the given ports (0: free ones) and waits for both "serving" lines.
    // `extra`: further options (--telemetry-udp H:P...).
    explicit SimdBench(int port = 0, int sensor_port = 0, const QStringList &extra = {})
    {
        process_.setProcessChannelMode(QProcess::MergedChannels);
        process_.start(QStringLiteral(STARBENCH_SIMD_EXECUTABLE),
                       QStringList{QStringLiteral("--port"), QString::number(port), QStringLiteral("--sensor-port"),
                                   QString::number(sensor_port)} +
                           extra);
        const QRegularExpression modbus(QStringLiteral("serving modbus-tcp on [0-9.]+:([0-9]+)\n"));
        const QRegularExpression sensor(QStringLiteral("serving star-sensor on [0-9.]+:([0-9]+)\n"));
        QDeadlineTimer deadline(5000);
        while (!deadline.hasExpired() && (port_ == 0 || sensor_port_ == 0)) {
            process_.waitForReadyRead(100);
            output_ += QString::fromUtf8(process_.readAll());
            if (const auto m = modbus.match(output_); m.hasMatch())
                port_ = m.captured(1).toInt();
            if (const auto m = sensor.match(output_); m.hasMatch())
                sensor_port_ = m.captured(1).toInt();
            if (process_.state() == QProcess::NotRunning)
                break;
        }
    }
    ~SimdBench()
    {
        if (process_.state() == QProcess::NotRunning)
            return;
        signal(SIGCONT);  // a stopped process does not act on SIGTERM
        process_.terminate();
        if (!process_.waitForFinished(5000))
            process_.kill();
        process_.waitForFinished(5000);
    }
    SimdBench(const SimdBench &) = delete;
    SimdBench &operator=(const SimdBench &) = delete;

    int port() const { return port_; }              // 0 when it did not start serving
    int sensorPort() const { return sensor_port_; }
    const QString &output() const { return output_; }

    // SIGSTOP, SIGCONT...: the process as a frozen or thawed instrument.
    void signal(int signal_number)
    {
        if (process_.state() != QProcess::NotRunning)
            ::kill(static_cast<pid_t>(process_.processId()), signal_number);
    }
    // SIGKILL and reap: the instruments vanish without a goodbye.
    void kill()
    {
        process_.kill();
        process_.waitForFinished(5000);
    }

private:
    QProcess process_;
    QString output_;
    int port_ = 0;
    int sensor_port_ = 0;
};

// The whole bench on `simd`, written to `dir`; returns its path.
inline QString writeSimdBench(const QTemporaryDir &dir, const SimdBench &simd)
{
    auto instrument = [&](int unit_id, const QString &map) {
        return QJsonObject{{QStringLiteral("backend"), QStringLiteral("modbus-tcp")},
                           {QStringLiteral("address"), QStringLiteral("127.0.0.1")},
                           {QStringLiteral("port"), simd.port()},
                           {QStringLiteral("unit_id"), unit_id},
                           {QStringLiteral("register_map"), map},
                           {QStringLiteral("response_timeout_ms"), 500}};
    };
    const QJsonObject devices{
        {QStringLiteral("turntable"), instrument(1, QStringLiteral("turntable-sim"))},
        {QStringLiteral("star_simulator"), instrument(2, QStringLiteral("star-simulator-sim"))},
        {QStringLiteral("star_sensor"), QJsonObject{{QStringLiteral("backend"), QStringLiteral("simd")},
                                                    {QStringLiteral("host"), QStringLiteral("127.0.0.1")},
                                                    {QStringLiteral("port"), simd.sensorPort()},
                                                    {QStringLiteral("timeout_ms"), 5000}}},
        {QStringLiteral("environment"), instrument(3, QStringLiteral("environment-sim"))}};
    const QString path = dir.filePath(QStringLiteral("simd-bench.json"));
    QFile file(path);
    if (file.open(QIODevice::WriteOnly))
        file.write(QJsonDocument(QJsonObject{{QStringLiteral("schema"), QStringLiteral("starbench.bench")},
                                             {QStringLiteral("version"), 1},
                                             {QStringLiteral("devices"), devices}})
                       .toJson());
    return path;
}

} // namespace starbench::testing_support
