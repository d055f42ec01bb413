//! A minimal model-exchange master, one for both FMI versions: forward Euler with a fixed
//! step, the event indicators checked after every step, the event iteration where one
//! changes sign. `direct.rs` (FMI 2.0) and `direct3.rs` (FMI 3.0) give it their calls
//! through [`Calls`]; the master itself is written once.

/// The model-exchange calls the master makes, on an instance in Continuous-Time Mode. Each
/// asserts its status is OK.
pub trait Calls {
    /// `fmiXGetContinuousStates`.
    fn get_states(&self, x: &mut [f64]);
    /// `fmiXGetEventIndicators`.
    fn get_indicators(&self, z: &mut [f64]);
    /// One evaluation: `fmiXSetTime` + `fmiXSetContinuousStates` + the derivatives + the
    /// event indicators; false if one of them did not return OK.
    fn evaluate(&self, t: f64, x: &[f64], dx: &mut [f64], z: &mut [f64]) -> bool;
    /// `fmiXCompletedIntegratorStep` with no state set before the present; its
    /// `enterEventMode`.
    fn completed_step(&self) -> bool;
    /// Event Mode, the event iteration, the continuous states into `x` if it changed them,
    /// Continuous-Time Mode again.
    fn handle_event(&self, x: &mut [f64]);
}

/// Forward Euler over an instance: one evaluation per step, and the event iteration at the
/// end of a step over which an indicator changed sign (or the FMU asked for it). Holds the
/// instance's time and states.
pub struct Euler<C: Calls, const NX: usize, const NZ: usize> {
    pub c: C,
    pub t: f64,
    pub x: [f64; NX],
    pub dx: [f64; NX],
    pub z: [f64; NZ],
    /// How many events the indicators showed.
    pub events: usize,
}

impl<C: Calls, const NX: usize, const NZ: usize> Euler<C, NX, NZ> {
    /// A master over an instance in Continuous-Time Mode at its current time `t`.
    pub fn new(c: C, t: f64) -> Self {
        let mut e = Euler {
            c,
            t,
            x: [0.0; NX],
            dx: [0.0; NX],
            z: [0.0; NZ],
            events: 0,
        };
        e.c.get_states(&mut e.x);
        e.c.get_indicators(&mut e.z);
        e.evaluate();
        e
    }

    /// One evaluation at (t, x): derivatives and event indicators.
    #[inline]
    pub fn evaluate(&mut self) {
        let ok = self.c.evaluate(self.t, &self.x, &mut self.dx, &mut self.z);
        assert!(ok, "an evaluation failed at t = {}", self.t);
    }

    /// One Euler step of `h`; at a sign change of an indicator, the event iteration at the
    /// step's end.
    pub fn step(&mut self, h: f64) {
        let before = self.z;
        for (x, dx) in self.x.iter_mut().zip(&self.dx) {
            *x += h * dx;
        }
        self.t += h;
        self.evaluate();
        let enter = self.c.completed_step();
        let crossed = before
            .iter()
            .zip(&self.z)
            .any(|(a, b)| (*a > 0.0) != (*b > 0.0));
        if crossed || enter {
            self.events += 1;
            self.c.handle_event(&mut self.x);
            self.evaluate();
        }
    }

    /// Steps of `h` until `t_end`.
    pub fn run_to(&mut self, t_end: f64, h: f64) {
        while self.t < t_end - 0.5 * h {
            self.step(h);
        }
    }
}
