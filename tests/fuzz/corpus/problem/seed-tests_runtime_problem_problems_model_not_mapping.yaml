model: ../../../../models/hoap3/hoap3.urdf
