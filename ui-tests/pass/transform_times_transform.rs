// Transform<A, B> * Transform<B, C> = Transform<A, C>: E^s_r · E^r_q = E^s_q, (1.13) twice
// (the paper's (2.17) is E^s_r = R̄₂ · R̄₁, a product of rotations).
use hassenpflug::Transform;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
    pub Q = "q";
}

fn main() {
    let quarter = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
    let e_sr = Transform::<S, R>::try_from_rows(quarter).expect("a rotation matrix");
    let e_rq = Transform::<R, Q>::try_from_rows(quarter).expect("a rotation matrix");
    let e_sq: Transform<S, Q> = e_sr * e_rq;
    assert_eq!(
        e_sq.to_rows(),
        [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]
    );
    // E^s_r · E^r_s = E^s_s = I (1.15)
    let e_ss: Transform<S, S> = e_sr * e_sr.transpose();
    assert_eq!(e_ss, Transform::identity());
}
