// SPDX-License-Identifier: AGPL-3.0-or-later
// LatestJob: work runs off the GUI thread, a newer request supersedes the waiting one, the
// result of a superseded or cancelled job never reaches the GUI, errors arrive as messages.
#include "splinewave/ui/latest_job.hpp"

#include <QThread>
#include <QtTest>

#include <atomic>

using splinewave::ui::LatestJob;

class LatestJobTest : public QObject {
  Q_OBJECT

private slots:
  void newestRequestWins() {
    LatestJob job;
    std::atomic<int> ran{0};
    QList<int> applied;
    QThread* gui = QThread::currentThread();
    std::atomic<bool> offThread{true};
    auto work = [&](int id, int sleepMs) {
      return [&, id, sleepMs]() -> LatestJob::Apply {
        if (QThread::currentThread() == gui) offThread = false;
        QThread::msleep(sleepMs);
        ++ran;
        return [&applied, id] { applied << id; };
      };
    };
    QSignalSpy discarded(&job, &LatestJob::discarded);
    job.submit(work(1, 150)); // runs
    job.submit(work(2, 0));   // waits, then is replaced
    job.submit(work(3, 0));   // waits, runs after 1
    QVERIFY(job.busy());
    QTRY_VERIFY(!job.busy());
    QCOMPARE(applied, QList<int>{3});
    QCOMPARE(ran.load(), 2); // job 2 never ran
    QCOMPARE(discarded.count(), 1);
    QVERIFY(offThread);
    QVERIFY(!job.busy());
  }

  void progressIsShownEvenWhenSuperseded() {
    // Channels arriving faster than they are reconstructed: each finished step still counts.
    LatestJob job;
    QList<int> applied;
    auto work = [&](int id, int sleepMs) {
      return [&applied, id, sleepMs]() -> LatestJob::Apply {
        QThread::msleep(sleepMs);
        return [&applied, id] { applied << id; };
      };
    };
    job.submit(work(1, 150), {}, true); // runs, superseded by 3 while it runs: still applied
    job.submit(work(2, 0), {}, true);   // waits, replaced before it starts: never runs
    job.submit(work(3, 0), {}, true);
    QTRY_VERIFY(!job.busy());
    QCOMPARE(applied, (QList<int>{1, 3}));
    // A cancelled one is not.
    job.submit(work(4, 50), {}, true);
    job.cancel();
    job.waitForIdle();
    QCOMPARE(applied, (QList<int>{1, 3}));
  }

  void cancelledResultIsDiscarded() {
    LatestJob job;
    bool applied = false;
    job.submit([&]() -> LatestJob::Apply {
      QThread::msleep(50);
      return [&applied] { applied = true; };
    });
    job.cancel();
    job.waitForIdle();
    QVERIFY(!applied);
  }

  void exceptionsBecomeMessages() {
    LatestJob job;
    QString message;
    job.submit([]() -> LatestJob::Apply { throw std::runtime_error("levels: too many"); },
               [&message](const QString& m) { message = m; });
    job.waitForIdle();
    QCOMPARE(message, QString("levels: too many"));
  }
};

QTEST_GUILESS_MAIN(LatestJobTest)
#include "latest_job_test.moc"
