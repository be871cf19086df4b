use cspace::doorway::*;
#[test]
fn scratch() {
    let room = Room::preset();
    let c = free_components(&room, 0.0, 0.02);
    let sizes = c.sizes();
    for (k, s) in sizes.iter().enumerate() {
        let idx = c.labels.iter().position(|&l| l as usize == k + 1).unwrap();
        let (i, j) = (idx % c.nx, idx / c.nx);
        eprintln!("comp {} size {} at {:?}", k + 1, s, (c.node(i, j).x, c.node(i,j).y));
    }
}
