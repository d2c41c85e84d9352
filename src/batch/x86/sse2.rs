use crate::batch::LaneJob;
pub(crate) fn run_f32<J: LaneJob<f32>>(job: J) {
    job.run::<f32>()
}
pub(crate) fn run_f64<J: LaneJob<f64>>(job: J) {
    job.run::<f64>()
}
