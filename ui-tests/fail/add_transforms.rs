// E^s_r + E^s_r is not a transformation (not orthonormal): add tensors via to_tensor().
use hassenpflug::Transform;

hassenpflug::frame! {
    pub S = "s";
    pub R = "r";
}

fn main() {
    let e_sr = Transform::<S, R>::identity();
    let _sum = e_sr + e_sr;
}
