# pvbatch read_xdmf.py RUN.xdmf FRAMES PARTICLES [DIMENSION]: ParaView's XDMF reader opens the index of a run
# (frame files referenced as RUN.frames/NNNNNN.h5:/field) with every frame and particle.
import sys

from paraview.simple import XDMFReader, servermanager

path, frames, particles = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
reader = XDMFReader(FileNames=[path])
reader.UpdatePipelineInformation()
times = reader.TimestepValues
assert len(times) == frames, f"{len(times)} time steps, expected {frames}"
reader.UpdatePipeline(times[-1])
data = servermanager.Fetch(reader)
if data.IsA("vtkCompositeDataSet"):
    it = data.NewIterator()
    it.InitTraversal()
    data = it.GetCurrentDataObject()
names = [data.GetPointData().GetArrayName(i) for i in range(data.GetPointData().GetNumberOfArrays())]
assert data.GetNumberOfPoints() == particles, f"{data.GetNumberOfPoints()} points, expected {particles}"
for name in ("id", "velocity", "damage"):
    assert name in names, f"no point array {name}: {names}"
if len(sys.argv) > 4 and sys.argv[4] == "3":
    bounds = data.GetBounds()
    assert bounds[5] > bounds[4], f"a 3D run with no z extent: bounds {bounds}"
print(f"paraview: {len(times)} frames, {data.GetNumberOfPoints()} particles, arrays {names}")
