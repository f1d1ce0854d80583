// The answer is E^n_b, body components to reference components; reading it
// as E^b_n (whose convention is whose) does not compile.
use hassenpflug::wahba::{self, Observation};
use hassenpflug::{Column, Transform};

hassenpflug::frame! {
    pub Inertial = "n";
    pub Body = "b";
}

fn main() {
    let seen = [
        Observation::try_new(Column::<Inertial>::new(1.0, 0.0, 0.0), Column::<Body>::new(0.0, 1.0, 0.0), 1.0).unwrap(),
        Observation::try_new(Column::<Inertial>::new(0.0, 1.0, 0.0), Column::<Body>::new(-1.0, 0.0, 0.0), 1.0).unwrap(),
    ];
    let found = wahba::q_method(&seen).unwrap();
    let _e_bn: Transform<Body, Inertial> = found.transform();
}
