//! CPU time of the benchmark's phases: [`CpuClock`], a stopwatch of the
//! calling thread's CPU time (Linux `/proc/thread-self/schedstat`, wall time
//! where that file is missing or unreadable), and [`PhaseTimes`], the
//! seconds of each phase of one mesh's run. A reading is one small file read
//! (a few µs) and never fails.

use std::time::Instant;

/// CPU seconds of the phases of one mesh (the calling thread's CPU time
/// from `/proc/thread-self/schedstat` on Linux, so that other processes on a
/// shared machine do not inflate them; wall time where that file is
/// missing). The inside test runs in parallel; its figure sums the CPU time
/// of its chunks on whichever threads ran them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PhaseTimes {
    /// Reading the mesh and the human segmentations.
    pub read: f64,
    /// Building the evaluator (human cut fields) and scoring None, Every
    /// and Human.
    pub prepare: f64,
    /// All variants' analyses.
    pub analyse: f64,
    /// Face labels from vertex labels, scoring every variant.
    pub score: f64,
    /// Writing the `.seg` files.
    pub write: f64,
    /// The skeleton inside test (Table 6.1) and the genus report.
    pub skeleton: f64,
}

impl PhaseTimes {
    /// The field-wise sum (all zero for none). O(n).
    ///
    /// ```
    /// use bfg_eval::psb::clock::PhaseTimes;
    /// let a = PhaseTimes { read: 1.0, score: 2.0, ..Default::default() };
    /// let s = PhaseTimes::sum([a, a]);
    /// assert_eq!((s.read, s.score, s.total()), (2.0, 4.0, 6.0));
    /// ```
    pub fn sum(all: impl IntoIterator<Item = PhaseTimes>) -> PhaseTimes {
        all.into_iter()
            .fold(PhaseTimes::default(), |a, b| PhaseTimes {
                read: a.read + b.read,
                prepare: a.prepare + b.prepare,
                analyse: a.analyse + b.analyse,
                score: a.score + b.score,
                write: a.write + b.write,
                skeleton: a.skeleton + b.skeleton,
            })
    }

    /// The total of the phases. O(1).
    pub fn total(&self) -> f64 {
        self.read + self.prepare + self.analyse + self.score + self.write + self.skeleton
    }
}

/// A stopwatch of the calling thread's CPU time (see [`PhaseTimes`]):
/// Linux `/proc/thread-self/schedstat`, else wall time. Each reading is one
/// small file read (a few µs); time on other threads is not counted.
///
/// ```
/// let mut clock = bfg_eval::psb::clock::CpuClock::start();
/// let busy: u64 = (0..100_000u64).sum();
/// assert!(busy > 0 && clock.lap() >= 0.0 && clock.seconds() >= 0.0);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct CpuClock {
    cpu_ns: Option<u64>,
    wall: Instant,
}

/// The calling thread's CPU nanoseconds so far (the first field of
/// `/proc/thread-self/schedstat`); `None` where the file is missing or odd.
fn thread_cpu_ns() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse().ok()
}

impl CpuClock {
    /// Starts the stopwatch (reads the thread's CPU time once).
    pub fn start() -> CpuClock {
        CpuClock {
            cpu_ns: thread_cpu_ns(),
            wall: Instant::now(),
        }
    }

    /// Seconds since [`CpuClock::start`]: thread CPU time, else wall time.
    pub fn seconds(&self) -> f64 {
        match (self.cpu_ns, thread_cpu_ns()) {
            (Some(a), Some(b)) => b.saturating_sub(a) as f64 * 1e-9,
            _ => self.wall.elapsed().as_secs_f64(),
        }
    }

    /// The seconds so far, and restarts.
    pub fn lap(&mut self) -> f64 {
        let s = self.seconds();
        *self = CpuClock::start();
        s
    }
}
