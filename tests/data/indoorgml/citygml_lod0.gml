<?xml version='1.0' encoding='UTF-8'?>
<!-- A CityGML 2.0 file, not IndoorGML: an excerpt (the XML declaration, the root, the
     building's envelope, id, attributes and footprint; its texture appearance left out)
     of tests/CS2_lod0.gml in the PyPI sdist citysmith 0.2.0.
     Licence: MIT, Copyright (c) 2026 banecronotse (the sdist's LICENSE). -->
<CityModel xmlns="http://www.opengis.net/citygml/2.0" xmlns:gml="http://www.opengis.net/gml" xmlns:bldg="http://www.opengis.net/citygml/building/2.0" xmlns:gen="http://www.opengis.net/citygml/generics/2.0" xmlns:xlink="http://www.w3.org/1999/xlink">
  <gml:boundedBy>
    <gml:Envelope srsName="epsg:25832" srsDimension="3">
      <gml:lowerCorner>564765.549 5934061.428 20.351</gml:lowerCorner>
      <gml:upperCorner>564778.632 5934076.269 44.783</gml:upperCorner>
    </gml:Envelope>
  </gml:boundedBy>
  <cityObjectMember><bldg:Building xmlns:app="http://www.opengis.net/citygml/appearance/2.0" gml:id="DEHHALKAJ0000ytX">
			<creationDate>2023-12-10</creationDate>
			<gen:stringAttribute name="citygrid_UnitID">
				<gen:value>DEHHALKAJ0000ytX</gen:value>
			</gen:stringAttribute>
			<gen:doubleAttribute name="Grundfläche 2D">
				<gen:value>155.304588</gen:value>
			</gen:doubleAttribute>
			<gen:doubleAttribute name="Grundhöhe NN">
				<gen:value>20.351</gen:value>
			</gen:doubleAttribute>
			<bldg:lod0FootPrint><gml:MultiSurface><gml:surfaceMember><gml:Polygon gml:id="UUID_4d2f1ba4-e8bb-56e5-9c83-45c74d6095f9"><gml:exterior><gml:LinearRing gml:id="UUID_a8490cfb-6794-53e9-ace5-f0eff6010951"><gml:posList srsDimension="3">564766.457 5934065.993 20.351 564766.404 5934066.389 20.351 564766.349 5934066.792 20.351 564765.852 5934070.478 20.351 564766.117 5934070.513 20.351 564765.734 5934073.354 20.351 564765.701 5934073.604 20.351 564765.671 5934073.827 20.351 564765.637 5934074.074 20.351 564765.613 5934074.256 20.351 564765.549 5934074.730 20.351 564766.193 5934074.818 20.351 564766.227 5934074.822 20.351 564766.357 5934074.840 20.351 564776.740 5934076.256 20.351 564776.838 5934076.269 20.351 564776.944 5934075.485 20.351 564776.944 5934075.482 20.351 564777.008 5934075.008 20.351 564777.032 5934074.826 20.351 564777.066 5934074.580 20.351 564777.096 5934074.356 20.351 564777.513 5934071.266 20.351 564777.743 5934071.297 20.351 564777.770 5934071.101 20.351 564777.918 5934069.999 20.351 564778.009 5934069.330 20.351 564778.193 5934067.960 20.351 564778.247 5934067.565 20.351 564778.277 5934067.338 20.351 564778.046 5934067.307 20.351 564778.468 5934064.185 20.351 564778.497 5934063.965 20.351 564778.551 5934063.567 20.351 564778.557 5934063.524 20.351 564778.632 5934062.963 20.351 564778.101 5934062.891 20.351 564778.096 5934062.890 20.351 564767.987 5934061.516 20.351 564767.344 5934061.428 20.351 564767.325 5934061.557 20.351 564767.307 5934061.693 20.351 564767.233 5934062.242 20.351 564766.827 5934065.250 20.351 564766.562 5934065.215 20.351 564766.457 5934065.993 20.351</gml:posList></gml:LinearRing></gml:exterior></gml:Polygon></gml:surfaceMember></gml:MultiSurface></bldg:lod0FootPrint></bldg:Building>
	</cityObjectMember>
</CityModel>