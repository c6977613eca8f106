<?xml version="1.0"?>
<root><camera><name>Camera</name><image_width>640</image_width><image_height>480</image_height><model><type>perspectiveProjWithoutDistortion</type><py>600</py><u0>320</u0><v0>240</v0></model></camera></root>
