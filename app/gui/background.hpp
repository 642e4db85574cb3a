#pragma once
// Where the console's background work runs, so that it never gets in the way of drawing.
//
// - Worker threads (SLAM, mission, AI, rendering, the robot link) run a little below the GUI
//   thread: on a laptop with two cores the GUI thread, which only draws, gets a CPU first.
//   Threads a worker starts (the simulator's, Mesa's llvmpipe) inherit its priority.
// - Long jobs (export, video import, the scene's route) run on backgroundPool(), not on Qt's
//   global pool: Qt 6.4's raster painter splits big fills and image draws over the global
//   pool and the GUI thread waits for them, so a job holding a global-pool thread for seconds
//   would freeze the window. Its threads are named "sitewalk-bg".
#include <QThread>
#include <QThreadPool>

namespace sitewalk::gui {

// How far below the GUI thread a worker runs (Linux nice steps; 0: as the GUI).
enum class WorkPriority { Render = 2, Worker = 4, Batch = 8 };

// Starts `thread` (not yet started) so that it runs at `priority` below the GUI thread.
void startBelowGui(QThread* thread, WorkPriority priority);
// The calling thread from now on (and the threads it starts later).
void lowerCurrentThread(WorkPriority priority);

// The pool for the console's long jobs (see above); at most 4 at once. Each job calls
// enterBackgroundJob() first: it names the thread and lowers it to WorkPriority::Batch.
QThreadPool* backgroundPool();
void enterBackgroundJob();

}  // namespace sitewalk::gui
