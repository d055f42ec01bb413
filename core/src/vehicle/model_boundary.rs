//! [`Vehicle`] on the model boundary: [`Model`]'s methods, each a call into the event loop
//! (`model`), the outputs (`outputs`), the checks of a restored state (`restore`) or Model
//! Exchange (`exchange`).

use super::events::ModeChange;
use super::model::{Vehicle, VehicleRamp};
use super::outputs::signal;
use super::params::VehicleParams;
use super::rhs::{DIM, Vector, VehicleInputs};
use crate::boundary::{AdvanceError, DiscreteUpdate, Model, Reached, Settings};
use fmu_interface::ValueError;

impl Model for Vehicle {
    type Reals = [f64; signal::COUNT];
    type Event = ModeChange;
    const ZERO_SLOPE: VehicleInputs = VehicleInputs::ZERO;

    fn interface() -> &'static fmu_interface::ModelInterface<Vehicle> {
        &super::variables::RAILVEHICLE
    }

    fn validate_params(p: &VehicleParams) -> Result<(), ValueError> {
        p.validate()
    }

    /// The vehicle at its static start at `t0` (docs/vehicle.md section 5); the track file
    /// of `params.track` is read here.
    fn new(
        params: VehicleParams,
        inputs: VehicleInputs,
        settings: Settings,
        t0: f64,
        stop_time: Option<f64>,
    ) -> Result<Vehicle, ValueError> {
        Vehicle::start(params, inputs, settings, t0, stop_time)
    }

    fn time(&self) -> f64 {
        self.t
    }
    fn params(&self) -> &VehicleParams {
        &self.fixed.params
    }
    fn settings(&self) -> &Settings {
        &self.settings
    }
    fn inputs(&self) -> VehicleInputs {
        self.segment().inputs_at(self.t)
    }

    /// Sets the inputs from the present on; the outputs reflect them at once, the modes are
    /// decided for them when time next advances.
    fn set_inputs(&mut self, ramp: &VehicleRamp) -> Result<(), ValueError> {
        self.take_inputs(ramp)
    }

    fn advance_to(
        &mut self,
        t: f64,
        ramp: &VehicleRamp,
        on_event: &mut dyn FnMut(&ModeChange),
    ) -> Result<(), AdvanceError> {
        self.advance(t, ramp, on_event, false).map(|_| ())
    }

    fn advance_to_event(
        &mut self,
        t: f64,
        ramp: &VehicleRamp,
        on_event: &mut dyn FnMut(&ModeChange),
    ) -> Result<Reached, AdvanceError> {
        self.advance(t, ramp, on_event, true)
    }

    fn reals(&self) -> [f64; signal::COUNT] {
        self.signals()
    }

    fn derivative(&self, s: usize) -> Option<f64> {
        (s < signal::COUNT)
            .then(|| self.signal_derivative(s))
            .flatten()
    }

    fn validate(&self) -> Result<(), ValueError> {
        self.check_restored()
    }

    const STATES: usize = DIM;
    type StateVector = Vector;

    fn hand_over_integration(&mut self) {
        self.external = true;
    }

    fn set_time(&mut self, t: f64) {
        self.t = t;
    }

    fn continuous_states(&self) -> &[f64] {
        &self.y
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        self.y.copy_from_slice(x);
    }

    fn derivatives(&self, dx: &mut [f64]) {
        dx.copy_from_slice(&self.exchange_derivatives());
    }

    fn event_indicators(&self, z: &mut [f64]) {
        z.copy_from_slice(&self.exchange_indicators());
    }

    fn nominals(&self, n: &mut [f64]) {
        n.copy_from_slice(&self.exchange_nominals());
    }

    fn directional_derivative(&self, dx: &[f64], du: &VehicleInputs, out: &mut [f64]) {
        out.copy_from_slice(&self.exchange_tangent(dx, du));
    }

    fn completed_step(&mut self) {
        self.exchange_fold_peaks();
    }

    fn update_discrete_states(
        &mut self,
        on_event: &mut dyn FnMut(&ModeChange),
    ) -> Result<DiscreteUpdate, AdvanceError> {
        self.exchange_update(on_event)
    }
}
