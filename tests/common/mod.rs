//! Helpers shared by integration tests (each test file that needs them
//! declares `mod common;`).

/// The largest error over the series of each of three signals against
/// `reference`, as a fraction of the reference's peak |value|.
pub fn errors_of_peak(a: &[[f64; 3]], reference: &[[f64; 3]]) -> [f64; 3] {
    std::array::from_fn(|j| {
        let peak = reference.iter().map(|r| r[j].abs()).fold(0.0, f64::max);
        let err = a
            .iter()
            .zip(reference)
            .map(|(x, r)| (x[j] - r[j]).abs())
            .fold(0.0, f64::max);
        err / peak
    })
}
