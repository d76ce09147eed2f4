// Helpers shared by the GUI tests: output paths, waiting for background jobs, and baseline image
// comparison (F3D style: a missing baseline writes the candidate and fails; a mismatch writes the
// candidate and a diff image next to it and fails).
#pragma once

#include <QImage>
#include <QString>

#include "gui/MainWindow.h"

namespace guitest {

QString outputPath(const QString& name);

// Window options for tests: no start-up scene, recovery files in recoveryDir, no timed autosave,
// never asks (restore, discard).
hairdig::MainWindowOptions quietWindowOptions(const QString& recoveryDir);

// Waits (processing events) until the window's job finished; returns its ok flag.
bool waitForJob(hairdig::MainWindow& w, int timeoutMs = 60000);

// Renders the viewport (forcing a fresh frame) and grabs it.
QImage grabViewport(hairdig::MainWindow& w);

// The whole window as a user sees it: a viewport fixed to a baseline size is released first (so it
// fills the central area), rendered, grabbed with the window, then fixed to its old size again.
// Returns a null image when the released viewport does not fill its part of the central splitter.
QImage grabWindow(hairdig::MainWindow& w);

// True when the viewport takes the full height of the central area and its width together with
// the other visible views of the central splitter (no empty band beside or below it).
bool viewportFillsCentralArea(hairdig::MainWindow& w);

struct ImageCompare {
  bool ok = false;
  double differingFraction = 1.0;   // pixels whose largest channel difference > channelTolerance
  QString message;
};

// Compares with <baselines>/<name>.png: a pixel differs when a channel differs by more than
// channelTolerance (0..255); the image passes when at most maxFraction of the pixels differ.
ImageCompare compareWithBaseline(const QImage& image, const QString& name, int channelTolerance = 40,
                                 double maxFraction = 0.02);

}  // namespace guitest
